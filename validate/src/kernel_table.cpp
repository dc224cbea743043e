#include "strapbench/validate/kernel_table.hpp"

#include "strapbench/io/error.hpp"
#include "strapbench/kernels/catalogue.hpp"

namespace strapbench::validate {

namespace {

std::vector<KernelEntry> catalogue_entries() {
  const auto nav = detail::nav_functions();
  const auto nav_lanes = detail::nav_lanes_functions();
  const auto alg = detail::algorithm_functions();
  const auto census = detail::censuses();
  const auto timing = detail::timing_functions();
  const auto batch_timing = detail::batch_timing_functions();
  const auto exact = detail::rotation_exact_flags();
  std::vector<KernelEntry> t;
  std::size_t i = 0;
  for_each_kernel([&]<class K>() {
    t.push_back({.info = &K::kInfo,
                 .kind = KernelKind::catalogue,
                 .origin = {},
                 .rotation_exact = exact[i],
                 .nav = nav[i],
                 .nav_lanes = nav_lanes[i],
                 .algorithm = alg[i],
                 .census = census[i],
                 .has_census = true,
                 .time_scalar_ns = timing[i],
                 .time_batch_ns = batch_timing[i],
                 .run = {}});
    ++i;
  });
  return t;
}

std::vector<KernelEntry>& table() {
  static std::vector<KernelEntry> t = catalogue_entries();
  return t;
}

std::string source_of(const KernelEntry& e) {
  if (e.kind == KernelKind::catalogue)
    return "the catalogue";
  if (e.kind == KernelKind::python)
    return "Python function " + e.origin;
  return (e.kind == KernelKind::program ? "--program " : "plugin ") + e.origin;
}

}  // namespace

const char* kind_name(KernelKind k) {
  switch (k) {
    case KernelKind::catalogue:
      return "catalogue";
    case KernelKind::plugin:
      return "plugin";
    case KernelKind::plugin_scalar:
      return "plugin-scalar";
    case KernelKind::program:
      return "program";
    case KernelKind::python:
      return "python";
  }
  return "?";
}

const std::vector<KernelEntry>& kernel_table() {
  return table();
}

const KernelEntry* find_kernel(std::string_view name) {
  for (const KernelEntry& k : table())
    if (k.info->name == name)
      return &k;
  return nullptr;
}

const KernelEntry& loaded_kernel(std::string_view name) {
  if (const KernelEntry* k = find_kernel(name))
    return *k;
  // The words of io::require_kernel, which the Python module's routes give too.
  throw io::InputError("--kernel: unknown kernel '" + std::string(name) + "' (see `strapbench kernels`)");
}

void add_kernel(KernelEntry e) {
  if (const KernelEntry* k = find_kernel(e.info->name))
    throw io::InputError("kernel '" + std::string(e.info->name) + "' of " + source_of(e) +
                         ": the name is taken by '" + std::string(k->info->name) + "' of " + source_of(*k));
  table().push_back(std::move(e));
}

void remove_kernel(std::string_view name) {
  std::vector<KernelEntry>& t = table();
  for (auto it = t.begin(); it != t.end(); ++it)
    if (it->kind != KernelKind::catalogue && it->info->name == name) {
      t.erase(it);
      return;
    }
}

}  // namespace strapbench::validate
