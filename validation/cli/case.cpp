// Reading and checking case files (see case.hpp).

#include "case.hpp"

#include "walters/error.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <string_view>

namespace walters::cli {

namespace {

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

// The dot-separated parts of a key, as std::getline splits it: "a..b" has an empty middle
// part, a trailing '.' adds none.
template <class Part> std::vector<Part> split_dotted(const std::string& dotted) {
  std::vector<Part> out;
  std::size_t begin = 0;
  while (begin < dotted.size()) {
    const std::size_t end = std::min(dotted.find('.', begin), dotted.size());
    out.emplace_back(dotted.data() + begin, end - begin);
    begin = end + 1;
  }
  return out;
}

std::vector<std::string> segments(const std::string& dotted) { return split_dotted<std::string>(dotted); }

bool matches(const std::string& pattern, const std::string& concrete) {
  const auto p = split_dotted<std::string_view>(pattern), c = split_dotted<std::string_view>(concrete);
  if (p.size() != c.size()) return false;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p[i] != "*" && p[i] != c[i]) return false;
  return true;
}

// The pattern with its '*' replaced by the instance names of `concrete` (for suggestions).
std::string instantiate(const std::string& pattern, const std::string& concrete) {
  const auto p = segments(pattern), c = segments(concrete);
  std::string out;
  for (std::size_t i = 0; i < p.size(); ++i)
    out += (i ? "." : "") + (p[i] == "*" && i < c.size() ? c[i] : p[i]);
  return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string show_number(double v) { return walters::format_value(v); }

std::string toml_type(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date or time";
  }
}

std::string show_node(const toml::node& n) {
  if (n.is_string()) return "\"" + n.as_string()->get() + "\"";
  if (n.is_floating_point()) return show_number(n.as_floating_point()->get());
  if (n.is_integer()) return std::to_string(n.as_integer()->get());
  if (n.is_boolean()) return n.as_boolean()->get() ? "true" : "false";
  std::ostringstream s;
  if (n.is_array()) s << *n.as_array();
  else if (n.is_table()) s << "{...}";
  else s << "?";
  return s.str();
}

// Checks one value against its key; appends problems (prefixed by `where`) or returns the value.
std::optional<Value> check_leaf(const Key& key, const std::string& name, const toml::node& n,
                                const std::string& where, std::vector<std::string>& problems) {
  Value v;
  v.type = key.type;
  v.line = static_cast<int>(n.source().begin.line);
  const std::string head = where + "key '" + name + "' ";
  auto bad_type = [&] {
    problems.push_back(head + "must be " + key.type_name() + ", got " + toml_type(n) + " " + show_node(n));
    return std::nullopt;
  };
  auto number_ok = [&](double x, const std::string& what) {
    if (!std::isfinite(x)) {
      problems.push_back(head + what + "must be finite, got " + show_number(x));
      return false;
    }
    if (!key.range.contains(x)) {
      problems.push_back(head + what + "must be " + key.range.text() + ", got " + show_number(x));
      return false;
    }
    return true;
  };
  switch (key.type) {
    case Type::number:
      if (!n.is_number()) return bad_type();
      v.number = n.value<double>().value();
      if (!number_ok(v.number, "")) return std::nullopt;
      return v;
    case Type::integer:
      if (!n.is_integer()) return bad_type();
      v.integer = n.as_integer()->get();
      if (!number_ok(static_cast<double>(v.integer), "")) return std::nullopt;
      return v;
    case Type::text:
      if (!n.is_string()) return bad_type();
      v.text = n.as_string()->get();
      if (!key.choices.empty() && std::find(key.choices.begin(), key.choices.end(), v.text) == key.choices.end()) {
        problems.push_back(head + "must be " + key.rule() + ", got \"" + v.text + "\"");
        return std::nullopt;
      }
      return v;
    case Type::number_list: {
      if (!n.is_array()) return bad_type();
      const auto& a = *n.as_array();
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (!a[i].is_number()) {
          problems.push_back(head + "element " + std::to_string(i + 1) + " must be a number, got " +
                             toml_type(a[i]) + " " + show_node(a[i]));
          return std::nullopt;
        }
        const double x = a[i].value<double>().value();
        if (!number_ok(x, "element " + std::to_string(i + 1) + " ")) return std::nullopt;
        v.list.push_back(x);
      }
      if (v.list.size() < key.min_items) {
        problems.push_back(head + "must have at least " + std::to_string(key.min_items) + " element(s), got " +
                           std::to_string(v.list.size()));
        return std::nullopt;
      }
      return v;
    }
  }
  return std::nullopt;
}

struct Leaf {
  std::string name;
  const toml::node* node;
};

void flatten(const toml::table& t, const std::string& prefix, std::vector<Leaf>& out,
             std::vector<std::pair<std::string, const toml::node*>>& tables) {
  for (auto&& [k, v] : t) {
    const std::string name = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (v.is_table()) {
      tables.emplace_back(name, &v);
      flatten(*v.as_table(), name, out, tables);
    } else {
      out.push_back({name, &v});
    }
  }
}

} // namespace

CaseError::CaseError(std::vector<std::string> problems)
    : std::runtime_error(join(problems)), problems_(std::move(problems)) {}

bool Range::contains(double v) const {
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::string Range::text() const {
  const bool lo_inf = std::isinf(lo), hi_inf = std::isinf(hi);
  if (lo_inf && hi_inf) return "finite";
  if (hi_inf) return std::string(lo_open ? "> " : ">= ") + show_number(lo);
  if (lo_inf) return std::string(hi_open ? "< " : "<= ") + show_number(hi);
  return std::string("in ") + (lo_open ? "(" : "[") + show_number(lo) + ", " + show_number(hi) + (hi_open ? ")" : "]");
}

Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
Range any_finite() { return {}; }
Range open_unit() { return {0.0, 1.0, true, true}; }
Range at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, true}; }

std::string Value::show() const {
  switch (type) {
    case Type::number: return show_number(number);
    case Type::integer: return std::to_string(integer);
    case Type::text: return "\"" + text + "\"";
    case Type::number_list: {
      std::string s = "[";
      for (std::size_t i = 0; i < list.size(); ++i) s += (i ? ", " : "") + show_number(list[i]);
      return s + "]";
    }
  }
  return "";
}

std::string Key::type_name() const {
  switch (type) {
    case Type::number: return "a number";
    case Type::integer: return "an integer";
    case Type::text: return "a string";
    case Type::number_list: return "an array of numbers";
  }
  return "";
}

std::string Key::rule() const {
  if (type == Type::text) {
    if (choices.empty()) return "a string";
    std::string s = "one of ";
    for (std::size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + ("\"" + choices[i] + "\"");
    return s;
  }
  std::string s = type_name() + (type == Type::number_list ? " each " : ", ") + range.text();
  return s;
}

Key number(std::string name, std::string unit, Range range, std::optional<double> fallback, std::string doc) {
  Key k{std::move(name), Type::number, std::move(unit), range, {}, std::nullopt, std::move(doc), 1, {}};
  if (fallback) {
    Value v;
    v.type = Type::number;
    v.number = *fallback;
    v.origin = "default";
    k.fallback = v;
  }
  return k;
}

Key integer(std::string name, Range range, std::optional<std::int64_t> fallback, std::string doc) {
  Key k{std::move(name), Type::integer, "-", range, {}, std::nullopt, std::move(doc), 1, {}};
  if (fallback) {
    Value v;
    v.type = Type::integer;
    v.integer = *fallback;
    v.origin = "default";
    k.fallback = v;
  }
  return k;
}

Key text(std::string name, std::vector<std::string> choices, std::optional<std::string> fallback, std::string doc) {
  Key k{std::move(name), Type::text, "", {}, std::move(choices), std::nullopt, std::move(doc), 1, {}};
  if (fallback) {
    Value v;
    v.type = Type::text;
    v.text = *fallback;
    v.origin = "default";
    k.fallback = v;
  }
  return k;
}

Key number_list(std::string name, std::string unit, Range range, std::optional<std::vector<double>> fallback,
                std::string doc) {
  Key k{std::move(name), Type::number_list, std::move(unit), range, {}, std::nullopt, std::move(doc), 1, {}};
  if (fallback) {
    Value v;
    v.type = Type::number_list;
    v.list = *fallback;
    v.origin = "default";
    k.fallback = v;
  }
  return k;
}

const Key* Schema::find(const std::string& concrete) const {
  for (const auto& k : keys)
    if (matches(k.name, concrete)) return &k;
  return nullptr;
}

const Value& Case::value(const std::string& key) const {
  for (const auto& [k, v] : values_)
    if (k == key) return v;
  throw std::logic_error("case " + file_.string() + ": no key '" + key + "' in the resolved case");
}
double Case::num(const std::string& key) const { return value(key).number; }
std::int64_t Case::integer(const std::string& key) const { return value(key).integer; }
const std::string& Case::text(const std::string& key) const { return value(key).text; }
const std::vector<double>& Case::list(const std::string& key) const { return value(key).list; }

std::vector<std::string> Case::instances(const std::string& prefix) const {
  for (const auto& [p, names] : instances_)
    if (p == prefix) return names;
  return {};
}

std::string Case::where(const std::string& key) const {
  for (const auto& [k, v] : values_)
    if (k == key) {
      if (v.origin == "--set") return "--set " + key + ": key '" + key + "'";
      return file_.string() + (v.line > 0 ? ":" + std::to_string(v.line) : "") + ": key '" + key + "'";
    }
  return file_.string() + ": key '" + key + "'";
}

std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t d = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    const std::size_t e = edit_distance(word, c);
    if (e < d) {
      d = e;
      best = c;
    }
  }
  return best;
}

std::pair<std::string, std::vector<std::string>> split_set(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) return {"", {}};
  std::vector<std::string> values;
  std::string cur;
  int depth = 0;
  bool quoted = false;
  for (const char ch : arg.substr(eq + 1)) {
    if (ch == '"') quoted = !quoted;
    if (!quoted && ch == '[') ++depth;
    if (!quoted && ch == ']') --depth;
    if (ch == ',' && depth == 0 && !quoted) {
      values.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  values.push_back(cur);
  return {arg.substr(0, eq), values};
}

Case load_case(const std::filesystem::path& file, const std::vector<Override>& overrides) {
  const std::string fname = file.string();
  toml::table root;
  try {
    root = toml::parse_file(fname);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw CaseError({fname + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                     ": TOML syntax error: " + std::string(e.description())});
  }

  // The study.
  const toml::node* study_node = root.get("study");
  if (!study_node) throw CaseError({fname + ": missing required key 'study' (a string: one of the studies of `walters help`)"});
  std::vector<std::string> names;
  for (const auto& s : schemas()) names.push_back(s.study);
  if (!study_node->is_string())
    throw CaseError({fname + ":" + std::to_string(study_node->source().begin.line) +
                     ": key 'study' must be a string, got " + toml_type(*study_node) + " " + show_node(*study_node)});
  const std::string study = study_node->as_string()->get();
  const Schema* schema = find_schema(study);
  if (!schema)
    throw CaseError({fname + ":" + std::to_string(study_node->source().begin.line) + ": key 'study' must be one of " +
                     [&] {
                       std::string s;
                       for (const auto& n : names) s += (s.empty() ? "" : ", ") + ("\"" + n + "\"");
                       return s;
                     }() +
                     ", got \"" + study + "\" (did you mean \"" + nearest(study, names) + "\"?)"});

  Case c(*schema, file);
  std::vector<std::string> problems;
  std::vector<Leaf> leaves;
  std::vector<std::pair<std::string, const toml::node*>> tables;
  flatten(root, "", leaves, tables);

  // Concrete names of every key that could be meant, for suggestions.
  auto suggestions = [&](const std::string& concrete) {
    std::vector<std::string> out;
    for (const auto& k : schema->keys) out.push_back(instantiate(k.name, concrete));
    return out;
  };

  // Instances of '*' tables, in file order.
  std::map<std::string, std::vector<std::pair<int, std::string>>> inst;
  for (const auto& k : schema->keys) {
    const auto star = k.name.find(".*.");
    if (star == std::string::npos) continue;
    const std::string prefix = k.name.substr(0, star);
    if (inst.count(prefix)) continue;
    auto& list = inst[prefix];
    for (const auto& [name, node] : tables) {
      const auto seg = segments(name);
      if (name.rfind(prefix + ".", 0) == 0 && seg.size() == segments(prefix).size() + 1)
        list.emplace_back(static_cast<int>(node->source().begin.line), seg.back());
    }
    std::sort(list.begin(), list.end());
  }

  // Values from the file.
  std::map<std::string, Value> found;
  for (const auto& leaf : leaves) {
    if (leaf.name == "study") continue;
    const int line = static_cast<int>(leaf.node->source().begin.line);
    const std::string where = fname + ":" + std::to_string(line) + ": ";
    const Key* key = schema->find(leaf.name);
    if (!key) {
      problems.push_back(where + "unknown key '" + leaf.name + "' for study \"" + study + "\" (did you mean '" +
                         nearest(leaf.name, suggestions(leaf.name)) + "'?)");
      continue;
    }
    if (auto v = check_leaf(*key, leaf.name, *leaf.node, where, problems)) {
      v->origin = "file";
      found[leaf.name] = *v;
    }
  }
  // A table where a value is expected (e.g. [flight.speed_m_s]) is a wrong type; a table no
  // key lives in (e.g. an empty [fligth]) is unknown.
  for (const auto& table : tables) {
    const auto& name = table.first;
    const auto& node = table.second;
    const std::string where = fname + ":" + std::to_string(node->source().begin.line) + ": ";
    if (const Key* key = schema->find(name)) {
      problems.push_back(where + "key '" + name + "' must be " + key->type_name() + ", got a table");
      continue;
    }
    const auto depth = segments(name).size();
    const bool known = std::any_of(schema->keys.begin(), schema->keys.end(), [&](const Key& k) {
      const auto seg = segments(k.name);
      if (seg.size() <= depth) return false;
      std::string prefix;
      for (std::size_t i = 0; i < depth; ++i) prefix += (i ? "." : "") + seg[i];
      return matches(prefix, name);
    });
    const bool reported = std::any_of(problems.begin(), problems.end(), [&](const std::string& p) {
      return p.find("unknown key '" + name + ".") != std::string::npos;
    });
    if (!known && !reported) {
      std::vector<std::string> tnames;
      for (const auto& k : schema->keys) {
        const auto seg = segments(instantiate(k.name, name));
        if (seg.size() > depth) {
          std::string prefix;
          for (std::size_t i = 0; i < depth; ++i) prefix += (i ? "." : "") + seg[i];
          tnames.push_back(prefix);
        }
      }
      problems.push_back(where + "unknown table [" + name + "] for study \"" + study + "\" (did you mean [" +
                         nearest(name, tnames) + "]?)");
    }
  }

  // Overrides.
  for (const auto& o : overrides) {
    const std::string where = "--set " + o.key + "=" + o.value + ": ";
    const Key* key = schema->find(o.key);
    if (!key) {
      problems.push_back(where + "unknown key '" + o.key + "' for study \"" + study + "\" (did you mean '" +
                         nearest(o.key, suggestions(o.key)) + "'?)");
      continue;
    }
    if (const auto star = key->name.find(".*."); star != std::string::npos) {
      const std::string prefix = key->name.substr(0, star);
      const std::string name = segments(o.key)[segments(prefix).size()];
      auto& list = inst[prefix];
      if (std::none_of(list.begin(), list.end(), [&](const auto& p) { return p.second == name; }))
        list.emplace_back(std::numeric_limits<int>::max(), name);
    }
    toml::table snippet;
    try {
      snippet = toml::parse("v = " + o.value);
    } catch (const toml::parse_error&) {
      snippet = toml::table{{"v", o.value}}; // a bare word: a string
    }
    if (auto v = check_leaf(*key, o.key, *snippet.get("v"), where, problems)) {
      v->origin = "--set";
      v->line = 0;
      found[o.key] = *v;
    }
  }

  // Table names become report headings and table cells: plain names only.
  for (const auto& [prefix, list] : inst)
    for (const auto& [line, name] : list) {
      const bool plain = !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
      });
      if (!plain) {
        std::string shown;
        for (const char ch : name) shown += ch == '\n' ? std::string("\\n") : std::string(1, ch);
        problems.push_back(fname + (line > 0 && line < std::numeric_limits<int>::max() ? ":" + std::to_string(line) : "") +
                           ": table [" + prefix + "." + shown + "]: the name must be 1 to 64 letters, digits, '_' or '-', got \"" +
                           shown + "\"");
      }
    }

  // Resolve in schema order; report missing required keys.
  for (const auto& entry : inst) c.instances_.emplace_back(entry.first, [&list = entry.second] {
    std::vector<std::string> n;
    for (const auto& p : list) n.push_back(p.second);
    return n;
  }());
  for (const auto& k : schema->keys) {
    std::vector<std::string> concrete;
    if (const auto star = k.name.find(".*."); star != std::string::npos) {
      const std::string prefix = k.name.substr(0, star);
      for (const auto& name : c.instances(prefix)) concrete.push_back(prefix + "." + name + k.name.substr(star + 2));
    } else {
      concrete.push_back(k.name);
    }
    for (const auto& name : concrete) {
      if (auto it = found.find(name); it != found.end()) {
        c.values_.emplace_back(name, it->second);
      } else if (k.fallback) {
        c.values_.emplace_back(name, *k.fallback);
      } else {
        // The line of the table the key belongs to, when there is one.
        std::string where = fname;
        const auto dot = name.rfind('.');
        if (dot != std::string::npos)
          for (const auto& [tname, node] : tables)
            if (tname == name.substr(0, dot)) where += ":" + std::to_string(node->source().begin.line);
        const bool have_problem = std::any_of(problems.begin(), problems.end(), [&](const std::string& p) {
          return p.find("key '" + name + "'") != std::string::npos;
        });
        if (!have_problem)
          problems.push_back(where + ": missing required key '" + name + "' (" + k.rule() +
                             (k.unit.empty() || k.unit == "-" ? "" : ", " + k.unit) + ": " + k.doc + ")");
      }
    }
  }
  if (problems.empty() && schema->cross_check)
    for (const auto& p : schema->cross_check(c)) problems.push_back(p);
  if (!problems.empty()) throw CaseError(problems);
  return c;
}

const Schema* find_schema(const std::string& study) {
  for (const auto& s : schemas())
    if (s.study == study) return &s;
  return nullptr;
}

Key acting_with(Key k, std::string acts_with) {
  k.acts_with = std::move(acts_with);
  return k;
}

std::string key_reference_markdown(const Schema* only) {
  std::string md;
  auto cell = [](std::string s) {
    std::string out;
    // A '|' inside a cell becomes U+2223 (the same bar): Doxygen 1.9.4 splits a table cell at an
    // escaped \| as well, and prints a numeric character reference as text.
    for (char ch : s) out += ch == '|' ? std::string("\u2223") : std::string(1, ch);
    return out;
  };
  for (const auto& s : schemas()) {
    if (only && &s != only) continue;
    md += "## Study " + s.study + ": " + s.title + "\n\n";
    md += "Thesis: " + s.reference + ". First line of the case file: `study = \"" + s.study + "\"`.\n\n";
    md += "| key | type and domain | unit | default | what |\n|---|---|---|---|---|\n";
    for (const auto& k : s.keys)
      md += "| `" + k.name + "` | " + cell(k.rule()) + " | " + (k.unit.empty() ? "-" : cell(k.unit)) + " | " +
            (k.fallback ? "`" + cell(k.fallback->show()) + "`" : std::string("required")) + " | " + cell(k.doc) + " |\n";
    md += "\nFields of `result.json`:\n\n| field | unit | what |\n|---|---|---|\n";
    for (const auto& f : s.results) md += "| `" + f.name + "` | " + cell(f.unit) + " | " + cell(f.doc) + " |\n";
    md += "\n";
  }
  return md;
}

} // namespace walters::cli
