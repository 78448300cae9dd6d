#include <autoland/base/params.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace autoland {

namespace {

template <class... Fs>
struct Overload : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overload(Fs...) -> Overload<Fs...>;

std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

double parseNumber(const std::string& text, const std::string& who, const std::string& name) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size()) {
    throw std::invalid_argument(who + ": " + name + " = '" + text + "' is not a number");
  }
  return v;
}

}  // namespace

double paramNumber(const ParamRef& ref) {
  return std::visit(Overload{[](double* p) { return *p; }, [](int* p) { return static_cast<double>(*p); },
                             [](bool* p) { return *p ? 1.0 : 0.0; },
                             [](std::size_t* p) { return static_cast<double>(*p); },
                             [](std::vector<double>*) { return std::numeric_limits<double>::quiet_NaN(); }},
                    ref);
}

bool paramIsList(const ParamRef& ref) { return std::holds_alternative<std::vector<double>*>(ref); }

std::string paramTypeName(const ParamRef& ref) {
  return std::visit(Overload{[](double*) { return "real"; }, [](int*) { return "integer"; }, [](bool*) { return "boolean"; },
                             [](std::size_t*) { return "count"; }, [](std::vector<double>*) { return "list"; }},
                    ref);
}

std::string paramText(const ParamRef& ref) {
  if (const auto* l = std::get_if<std::vector<double>*>(&ref)) {
    std::string s;
    for (double v : **l) s += (s.empty() ? "" : ",") + number(v);
    return s;
  }
  if (const auto* b = std::get_if<bool*>(&ref)) return **b ? "true" : "false";
  return number(paramNumber(ref));
}

void assignParam(const ParamRef& ref, double value, const std::string& who, const std::string& name) {
  if (!std::isfinite(value)) throw std::invalid_argument(who + ": " + name + " = " + number(value) + " must be finite");
  const auto whole = [&](double lo) {
    if (value != std::floor(value) || value < lo || std::fabs(value) > 1e15) {
      throw std::invalid_argument(who + ": " + name + " = " + number(value) + " must be a whole number" +
                                  (lo >= 0 ? " >= 0" : ""));
    }
  };
  std::visit(Overload{[&](double* p) { *p = value; },
                      [&](int* p) {
                        whole(-1e15);
                        if (std::fabs(value) > 2e9) {
                          throw std::invalid_argument(who + ": " + name + " = " + number(value) + " is too large");
                        }
                        *p = static_cast<int>(value);
                      },
                      [&](bool* p) {
                        if (value != 0.0 && value != 1.0) {
                          throw std::invalid_argument(who + ": " + name + " = " + number(value) + " must be 0 or 1 (false or true)");
                        }
                        *p = value != 0.0;
                      },
                      [&](std::size_t* p) {
                        whole(0);
                        *p = static_cast<std::size_t>(value);
                      },
                      [&](std::vector<double>*) {
                        throw std::invalid_argument(who + ": " + name + " is a list of numbers, not one number");
                      }},
             ref);
}

void assignParamList(const ParamRef& ref, const std::vector<double>& values, const std::string& who, const std::string& name) {
  auto* const* list = std::get_if<std::vector<double>*>(&ref);
  if (!list) throw std::invalid_argument(who + ": " + name + " is one number, not a list");
  for (double v : values) {
    if (!std::isfinite(v)) throw std::invalid_argument(who + ": " + name + " holds " + number(v) + " (must be finite)");
  }
  **list = values;
}

void assignParamText(const ParamRef& ref, const std::string& text, const std::string& who, const std::string& name) {
  if (paramIsList(ref)) {
    std::vector<double> values;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = text.find(',', start);
      values.push_back(parseNumber(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start), who, name));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    assignParamList(ref, values, who, name);
    return;
  }
  assignParam(ref, std::holds_alternative<bool*>(ref) ? parseParamValue(text, who, name) : parseNumber(text, who, name), who,
              name);
}

double parseParamValue(const std::string& text, const std::string& who, const std::string& name) {
  if (text == "true") return 1.0;
  if (text == "false") return 0.0;
  return parseNumber(text, who, name);
}

void checkParamRange(const ParamRef& ref, double lo, double hi, const std::string& who, const std::string& name) {
  const auto check = [&](double v) {
    if (!(v >= lo && v <= hi)) {
      throw std::invalid_argument(who + ": " + name + " = " + number(v) + " is outside [" + number(lo) + ", " + number(hi) + "]");
    }
  };
  if (const auto* l = std::get_if<std::vector<double>*>(&ref)) {
    for (double v : **l) check(v);
    return;
  }
  if (std::holds_alternative<bool*>(ref)) return;
  check(paramNumber(ref));
}

void throwUnknownParam(const std::string& who, const std::string& name, const std::vector<std::string>& known) {
  std::string list;
  for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
  throw std::invalid_argument(who + ": unknown parameter '" + name + "' (known: " + list + ")");
}

std::string paramHelp(const std::vector<ParamDoc>& docs) {
  std::string out;
  for (const ParamDoc& d : docs) {
    out += "  " + d.name + " (" + d.type + (d.unit.empty() ? "" : ", " + d.unit);
    if (d.type != "boolean") out += ", " + number(d.lo) + " to " + number(d.hi);
    out += ", default " + d.default_text + "): " + d.doc + "\n";
  }
  return out;
}

}  // namespace autoland
