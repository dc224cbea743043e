// Baselines as JSON (nlohmann::json: its parse errors carry the byte offset, turned here into a line).
#include "strapbench/gates/baseline.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string_view>
#include <tuple>

#include <nlohmann/json.hpp>

#include "strapbench/io/error.hpp"
#include "strapbench/io/json.hpp"
#include "strapbench/io/text_table.hpp"

namespace strapbench::gates {

namespace {

constexpr const char* kFormat = "strapbench-gate-baseline/1";

long line_of(const std::string& text, std::size_t byte) {
  long line = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i)
    line += text[i] == '\n';
  return line;
}

}  // namespace

Baseline read_baseline(const std::string& path, const std::string& gate) {
  std::ifstream f(path, std::ios::binary);
  if (!f)
    throw io::InputError(io::where(path, 0, "cannot open the baseline (write one with --update)"));
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw io::InputError(
        io::where(path, line_of(text, e.byte == 0 ? 0 : e.byte - 1), "not JSON: " + std::string(e.what())));
  }
  auto field_error = [&](const std::string& field, const std::string& what) {
    return io::InputError(io::where(path, 0, field + ": " + what));
  };
  if (!j.is_object())
    throw field_error("(top level)", "not an object");
  if (!j.contains("format") || j["format"] != kFormat)
    throw field_error("format", std::string("must be \"") + kFormat + "\"");
  if (!j.contains("gate") || !j["gate"].is_string() || j["gate"] != gate)
    throw field_error("gate", "must be \"" + gate + "\" (is this the " + gate + " gate's baseline?)");
  if (!j.contains("rows") || !j["rows"].is_array())
    throw field_error("rows", "missing or not an array");
  Baseline b;
  b.gate = gate;
  if (j.contains("made_by") && j["made_by"].is_string())
    b.made_by = j["made_by"].get<std::string>();
  std::set<std::tuple<std::string, std::string, std::string>> keys;
  const auto& rows = j["rows"];
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string at = "rows[" + std::to_string(i) + "]";
    const auto& r = rows[i];
    if (!r.is_object())
      throw field_error(at, "not an object");
    Row row;
    for (auto [name, dst] :
         {std::pair{"kernel", &row.kernel}, {"item", &row.item}, {"metric", &row.metric}}) {
      if (!r.contains(name) || !r[name].is_string() || r[name].get<std::string>().empty())
        throw field_error(at + "." + name, "missing or not a non-empty string");
      *dst = r[name].get<std::string>();
    }
    for (auto [name, dst] : {std::pair{"value", &row.value}, {"floor", &row.floor}}) {
      if (std::string_view(name) == "value" && r.contains(name) && r[name].is_null()) {
        *dst = std::nan("");  // the kernel diverged there when the baseline was written
        continue;
      }
      if (!r.contains(name) || !r[name].is_number())
        throw field_error(at + "." + name, "missing or not a number");
      *dst = r[name].get<double>();
      if (!std::isfinite(*dst) || *dst < 0)
        throw field_error(at + "." + name, "must be finite and >= 0");
    }
    if (!keys.insert({row.kernel, row.item, row.metric}).second)
      throw field_error(at, "a second row for " + row.kernel + " " + row.item + " " + row.metric);
    b.rows.push_back(std::move(row));
  }
  return b;
}

void write_baseline(const std::string& path, const Baseline& b) {
  io::Json rows = io::Json::array();
  for (const Row& r : b.rows)  // a NaN value (the kernel diverged there) is written null, with its reason
    rows.push_back({{"kernel", r.kernel},
                    {"item", r.item},
                    {"metric", r.metric},
                    {"value", r.value},
                    {"floor", r.floor}});
  const io::Json j = {{"format", kFormat}, {"gate", b.gate}, {"made_by", b.made_by}, {"rows", rows}};
  io::write_json(path, j, 2);  // one row a line: a diff shows what a commit changed
}

}  // namespace strapbench::gates
