#include "strapbench/io/json.hpp"

#include <cmath>
#include <vector>

#include "strapbench/io/text_table.hpp"

namespace strapbench::io {

namespace {

constexpr double kTwoTo53 = 9007199254740992.0;  // every integer below it in magnitude is a double

std::string escaped(const Json& j) {
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string scalar_text(const Json& j) {
  if (j.is_number_float()) {
    const double x = j.get<double>();
    if (!std::isfinite(x))
      return "null";
    if (x == std::trunc(x) && std::fabs(x) < kTwoTo53 && !(x == 0.0 && std::signbit(x)))
      return std::to_string(static_cast<long long>(x));
  }
  return escaped(j);
}

bool is_container(const Json& j) {
  return j.is_object() || j.is_array();
}

bool holds_container(const Json& j) {
  for (const Json& m : j)
    if (is_container(m))
      return true;
  return false;
}

/// The non-finite numbers of an array and of the arrays in it (objects in it carry their own reasons).
struct NonFinite {
  std::size_t count = 0, values = 0;
  std::vector<std::size_t> first_at;
  double first = 0.0;
};

void scan(const Json& a, std::vector<std::size_t>& at, NonFinite& nf) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Json& e = a[i];
    at.push_back(i);
    if (e.is_array()) {
      scan(e, at, nf);
    } else if (e.is_number()) {
      ++nf.values;
      if (e.is_number_float() && !std::isfinite(e.get<double>()) && nf.count++ == 0) {
        nf.first_at = at;
        nf.first = e.get<double>();
      }
    }
    at.pop_back();
  }
}

/// Why the value of a member is, or holds, a null written for a non-finite number; empty if it is not.
std::string reason_of(const Json& v) {
  if (v.is_number_float())
    return std::isfinite(v.get<double>()) ? "" : null_reason(v.get<double>());
  if (!v.is_array())
    return "";
  NonFinite nf;
  std::vector<std::size_t> at;
  scan(v, at, nf);
  if (nf.count == 0)
    return "";
  std::string why = null_reason(nf.first) + " at ";
  for (std::size_t i : nf.first_at)
    why.append("[").append(std::to_string(i)).append("]");
  return why.append(", ")
      .append(std::to_string(nf.count))
      .append(" of ")
      .append(std::to_string(nf.values))
      .append(" values");
}

void newline(std::string& out, int depth) {
  out += '\n';
  out.append(2 * std::size_t(depth), ' ');
}

void write(std::string& out, const Json& j, int depth, int expand) {
  if (!is_container(j)) {
    out += scalar_text(j);
    return;
  }
  const bool object = j.is_object();
  if (j.empty()) {
    out += object ? "{}" : "[]";
    return;
  }
  const bool open = depth == 0 || (depth < expand && holds_container(j));
  bool first = true;
  auto member = [&](const std::string* key, const Json& v) {
    out += first ? "" : open ? "," : ", ";
    if (open)
      newline(out, depth + 1);
    first = false;
    if (key)
      out += escaped(Json(*key)) + ": ";
    write(out, v, depth + 1, expand);
  };
  out += object ? '{' : '[';
  if (object) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      member(&it.key(), it.value());
      if (const std::string why = reason_of(it.value()); !why.empty()) {
        const std::string key = it.key() + kNullReasonSuffix;
        member(&key, Json(why));
      }
    }
  } else {
    for (const Json& e : j)
      member(nullptr, e);
  }
  if (open)
    newline(out, depth);
  out += object ? '}' : ']';
}

}  // namespace

std::string null_reason(double x) {
  return std::isnan(x) ? "non-finite (nan)" : x > 0 ? "non-finite (inf)" : "non-finite (-inf)";
}

std::string json_text(const Json& j, int expand) {
  std::string out;
  write(out, j, 0, expand);
  return out + "\n";
}

void write_json(const std::string& path, const Json& j, int expand) {
  write_file_atomic(path, json_text(j, expand));
}

}  // namespace strapbench::io
