// One typed table per params struct: each member's name, type, unit, range and one-line doc, and the
// functions derived from it: listing (sites.json), setting by name (--param, --params files, overrides),
// range checks (validate()) and help text. A struct keeps only the checks that tie members together (a
// sum of weights, an ordered pair of thresholds) by hand.
// Tables are built once and read-only after: thread-safe to read.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace autoland {

// Every scalar parameter by name, in table order (integers and booleans as numbers).
using ParamList = std::vector<std::pair<std::string, double>>;

// The member a table entry stands for, with its type.
using ParamRef = std::variant<double*, int*, bool*, std::size_t*, std::vector<double>*>;

template <class P>
struct ParamField {
  std::string name;
  std::string unit;  // "m", "rad", "px", "" (a ratio or a count)
  double lo = 0.0;   // inclusive range of the value (of every element of a list)
  double hi = 0.0;
  std::string doc;
  std::function<ParamRef(P&)> ref;
};

template <class P>
using ParamTable = std::vector<ParamField<P>>;

// A table entry without its struct: for registries and --help.
struct ParamDoc {
  std::string name, type, unit, doc, default_text;
  double lo = 0.0, hi = 0.0;
};

// Type-erased steps (params.cpp). Messages start with `who` and name the parameter and the value.
double paramNumber(const ParamRef& ref);  // lists: NaN
bool paramIsList(const ParamRef& ref);
std::string paramTypeName(const ParamRef& ref);
std::string paramText(const ParamRef& ref);
void assignParam(const ParamRef& ref, double value, const std::string& who, const std::string& name);
void assignParamList(const ParamRef& ref, const std::vector<double>& values, const std::string& who,
                     const std::string& name);
void assignParamText(const ParamRef& ref, const std::string& text, const std::string& who, const std::string& name);
void checkParamRange(const ParamRef& ref, double lo, double hi, const std::string& who, const std::string& name);
// A scalar value from text: a number, or true / false (1 / 0).
double parseParamValue(const std::string& text, const std::string& who, const std::string& name);
[[noreturn]] void throwUnknownParam(const std::string& who, const std::string& name, const std::vector<std::string>& known);

template <class P>
const ParamField<P>& findParam(const ParamTable<P>& table, const std::string& name, const std::string& who) {
  for (const ParamField<P>& f : table) {
    if (f.name == name) return f;
  }
  std::vector<std::string> known;
  for (const ParamField<P>& f : table) known.push_back(f.name);
  throwUnknownParam(who, name, known);
}

template <class P>
bool hasParam(const ParamTable<P>& table, const std::string& name) {
  for (const ParamField<P>& f : table) {
    if (f.name == name) return true;
  }
  return false;
}

// The scalar members in table order (lists are left out).
template <class P>
ParamList listParams(const P& params, const ParamTable<P>& table) {
  P copy = params;
  ParamList out;
  for (const ParamField<P>& f : table) {
    const ParamRef r = f.ref(copy);
    if (!paramIsList(r)) out.emplace_back(f.name, paramNumber(r));
  }
  return out;
}

// Sets one member: a finite number; integers and counts must be whole, booleans 0 or 1.
template <class P>
void setParam(P& params, const ParamTable<P>& table, const std::string& name, double value, const std::string& who) {
  assignParam(findParam(table, name, who).ref(params), value, who, name);
}
template <class P>
void setParamList(P& params, const ParamTable<P>& table, const std::string& name, const std::vector<double>& values,
                  const std::string& who) {
  assignParamList(findParam(table, name, who).ref(params), values, who, name);
}
// From text: a number, true/false for booleans, comma-separated numbers for lists.
template <class P>
void setParamText(P& params, const ParamTable<P>& table, const std::string& name, const std::string& text,
                  const std::string& who) {
  assignParamText(findParam(table, name, who).ref(params), text, who, name);
}

// Every member inside its table range (NaN is outside).
template <class P>
void checkParams(const P& params, const ParamTable<P>& table, const std::string& who) {
  P copy = params;
  for (const ParamField<P>& f : table) checkParamRange(f.ref(copy), f.lo, f.hi, who, f.name);
}

template <class P>
std::vector<ParamDoc> paramDocs(const P& defaults, const ParamTable<P>& table) {
  P copy = defaults;
  std::vector<ParamDoc> out;
  for (const ParamField<P>& f : table) {
    const ParamRef r = f.ref(copy);
    out.push_back({f.name, paramTypeName(r), f.unit, f.doc, paramText(r), f.lo, f.hi});
  }
  return out;
}

// The entries of a nested struct's table, reached through `member`, for the outer struct's table.
template <class P, class Sub>
void appendParams(ParamTable<P>& out, const ParamTable<Sub>& sub, Sub& (*member)(P&)) {
  for (const ParamField<Sub>& f : sub) {
    auto inner = f.ref;
    out.push_back({f.name, f.unit, f.lo, f.hi, f.doc, [inner, member](P& p) { return inner(member(p)); }});
  }
}

// Lines for --help: "  name (type, unit, [lo, hi], default D): doc".
std::string paramHelp(const std::vector<ParamDoc>& docs);

}  // namespace autoland
