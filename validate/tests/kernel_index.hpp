// Tests' lookup of a catalogue kernel by name in validate's kernel_table(): an unknown name fails the test.
#pragma once

#include <cstddef>
#include <string>

#include <gtest/gtest.h>

#include "strapbench/validate/kernel_table.hpp"

namespace strapbench::validate::test {

/// Index of `name` in kernel_table(); 0 (the seed) after recording a failure when there is none, so that a
/// caller indexing with it stays in range.
inline int kernel_index(const std::string& name) {
  const auto& t = kernel_table();
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i].info->name == name)
      return int(i);
  ADD_FAILURE() << "no kernel named " << name;
  return 0;
}

}  // namespace strapbench::validate::test
