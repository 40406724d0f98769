#include "experiments/sweep/sweep_spec.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "experiments/sweep/toml_text.h"
#include "io/number_text.h"

namespace overtake::experiments {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Fail(const fs::path& source, const std::string& key, const std::string& why) {
  throw SweepError(source.string() + ": " + key + ": " + why);
}

// A scalar (number, boolean, string) as TOML text, or "" for anything else.
std::string ScalarText(const toml::node& node) {
  if (const auto* v = node.as_integer()) return std::to_string(v->get());
  if (const auto* v = node.as_floating_point()) return io::NumberText(v->get());
  if (const auto* v = node.as_boolean()) return v->get() ? "true" : "false";
  if (const auto* v = node.as_string()) return QuotedString(v->get());
  return "";
}

// Any value as TOML text (arrays of scalars included, e.g. traffic.scenario); "" for tables.
// An array is "[a, b]" of its items' ScalarText rather than toml++'s "[ a, b ]" with 17-digit
// floats: the text is recorded in point.json, and another text would make earlier results stale.
std::string ValueText(const toml::node& node) {
  if (const auto* array = node.as_array()) {
    std::string out = "[";
    for (const toml::node& item : *array) {
      const std::string text = ScalarText(item);
      if (text.empty()) return "";
      out += (out.size() > 1 ? ", " : "") + text;
    }
    return out + "]";
  }
  return ScalarText(node);
}

// (dotted key, node) of every leaf under `table`, in source order: a nested table
// [grid.traffic] flow = ... gives "traffic.flow", as does a quoted "traffic.flow".
void Flatten(const toml::table& table, const std::string& prefix,
             std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (const auto& [key, node] : table) {
    const std::string dotted = prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const auto* sub = node.as_table()) {
      Flatten(*sub, dotted, out);
    } else {
      out.emplace_back(dotted, &node);
    }
  }
}

std::vector<std::pair<std::string, const toml::node*>> LeavesInSourceOrder(const toml::table& table) {
  std::vector<std::pair<std::string, const toml::node*>> leaves;
  Flatten(table, "", leaves);
  std::stable_sort(leaves.begin(), leaves.end(), [](const auto& a, const auto& b) {
    const auto& pa = a.second->source().begin;
    const auto& pb = b.second->source().begin;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });
  return leaves;
}

fs::path ResolveBase(const std::string& base, const fs::path& source) {
  const fs::path p(base);
  if (p.is_absolute()) return p;
  const fs::path beside = source.parent_path() / p;
  if (fs::exists(beside)) return fs::absolute(beside).lexically_normal();
  if (fs::exists(p)) return fs::absolute(p).lexically_normal();
  Fail(source, "base", "no file " + base + " (relative to the sweep file or to the current directory)");
}

GridAxis ReadAxis(const std::string& key, const toml::node& node, const fs::path& source) {
  const std::string name = "grid." + key;
  const auto* array = node.as_array();
  if (array == nullptr) Fail(source, name, "expected an array of values, e.g. [2, 4, 6]");
  if (array->empty()) Fail(source, name, "expected at least one value, got []");
  GridAxis axis{key, {}};
  for (const toml::node& item : *array) {
    const std::string text = ScalarText(item);
    if (text.empty()) Fail(source, name, "expected numbers, booleans or strings in the array");
    if (std::find(axis.values.begin(), axis.values.end(), text) != axis.values.end()) {
      Fail(source, name, "value " + text + " is listed twice");
    }
    axis.values.push_back(text);
  }
  return axis;
}

}  // namespace

SweepSpec ParseSweepSpec(const std::string& toml_text, const fs::path& source) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream out;
    out << source.string() << ":" << e.source().begin.line << ": " << e.description();
    throw SweepError(out.str());
  }
  SweepSpec spec;
  spec.source = source;
  bool has_base = false;
  for (const auto& [key_node, node] : root) {
    const std::string key(key_node.str());
    if (key == "base") {
      const auto* s = node.as_string();
      if (s == nullptr) Fail(source, key, "expected a string (path of the base run config)");
      spec.base = ResolveBase(s->get(), source);
      has_base = true;
    } else if (key == "grid" || key == "set") {
      const auto* table = node.as_table();
      if (table == nullptr) Fail(source, key, "expected a table [" + key + "]");
      for (const auto& [leaf, value] : LeavesInSourceOrder(*table)) {
        if (key == "grid") {
          spec.grid.push_back(ReadAxis(leaf, *value, source));
          continue;
        }
        const std::string text = ValueText(*value);
        if (text.empty()) Fail(source, "set." + leaf, "expected a number, boolean, string or array of them");
        spec.fixed.push_back({leaf, text});
      }
    } else {
      Fail(source, key, "unknown key (a sweep file has base, [grid] and [set])");
    }
  }
  if (!has_base) Fail(source, "base", "missing: name the base run config, e.g. base = \"../configs/paper.toml\"");
  for (const GridAxis& axis : spec.grid) {
    for (const Assignment& a : spec.fixed) {
      if (a.key == axis.key) Fail(source, "set." + a.key, "also in [grid]: a key is either swept or fixed");
    }
  }
  return spec;
}

SweepSpec ReadSweepSpec(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw SweepError(path.string() + ": cannot open sweep file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseSweepSpec(text.str(), path);
}

}  // namespace overtake::experiments
