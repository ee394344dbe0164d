// The checks of what Python hands the bindings: integer, real and yes/no arguments (Int, Real, Flag) and dicts read as
// configuration tables (table_config), one definition for every binding.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "bindings.hpp"
#include "soc/core/error.hpp"
#include "soc/io/names.hpp"

namespace py = pybind11;

namespace soc::python {

namespace {

// A value for an error message: its type and repr, cut short.
std::string shown(const py::handle& v) {
  std::string text;
  try {
    text = py::repr(v).cast<std::string>();
  } catch (const py::error_already_set&) {
    text = "?";
  }
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return fmt::format("{} {}", py::type::of(v).attr("__name__").cast<std::string>(), printable(text));
}

// A NumPy bool (numpy.bool_): a dtype of kind 'b'.
bool is_numpy_bool(const py::handle& v) {
  if (!py::hasattr(v, "dtype")) return false;
  try {
    return py::getattr(v, "dtype").attr("kind").cast<std::string>() == "b";
  } catch (const py::error_already_set&) {
    return false;
  } catch (const py::cast_error&) {
    return false;
  }
}

// An integer: not a bool (Python's or NumPy's), something with __index__.
bool is_integer(const py::handle& v) {
  if (PyLong_CheckExact(v.ptr())) return true;  // the common case, without the attribute lookup below
  return !PyBool_Check(v.ptr()) && PyIndex_Check(v.ptr()) != 0 && !is_numpy_bool(v);
}

// The integer value of `v` (is_integer), with `overflow` set (-1 or 1) when it does not fit 64 bits.
long long integer_value(const py::handle& v, int& overflow) {
  const py::object i = py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr()));
  if (!i) throw py::error_already_set();
  const long long x = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
  if (x == -1 && PyErr_Occurred() != nullptr) throw py::error_already_set();
  if (overflow != 0) return 0;
  return x;
}

}  // namespace

std::int64_t Int::in(std::string_view what, std::int64_t low, std::int64_t high) const {
  if (!is_integer(value)) throw ConfigError(fmt::format("{}: expected an integer, got {}", what, shown(value)));
  int overflow = 0;
  const long long x = integer_value(value, overflow);
  if (overflow != 0 || x < low || x > high) {
    throw ConfigError(fmt::format("{} = {} is out of range: must be in [{}, {}]", what,
                                  printable(py::str(value).cast<std::string>().substr(0, 40)), low, high));
  }
  return x;
}

double Real::get(std::string_view what) const {
  const bool number = PyFloat_Check(value.ptr()) || is_integer(value) ||
                      (!PyBool_Check(value.ptr()) && !PyUnicode_Check(value.ptr()) && !PyBytes_Check(value.ptr()) &&
                       !is_numpy_bool(value) && py::hasattr(value, "__float__"));
  if (!number) throw ConfigError(fmt::format("{}: expected a number, got {}", what, shown(value)));
  const double x = PyFloat_AsDouble(value.ptr());
  if (x == -1.0 && PyErr_Occurred() != nullptr) {
    PyErr_Clear();  // an integer past a double's range, or a __float__ that fails
    throw ConfigError(fmt::format("{}: {} is not a number a double holds", what, shown(value)));
  }
  return x;
}

bool Flag::get(std::string_view what) const {
  if (PyBool_Check(value.ptr())) return value.ptr() == Py_True;
  if (is_numpy_bool(value) && py::hasattr(value, "__bool__")) return py::bool_(value);
  throw ConfigError(fmt::format("{}: expected True or False, got {}", what, shown(value)));
}

std::uint64_t Int::seed(std::string_view what, std::uint64_t low) const {
  constexpr auto kHigh = std::numeric_limits<std::uint64_t>::max();
  if (!is_integer(value)) throw ConfigError(fmt::format("{}: expected an integer, got {}", what, shown(value)));
  const py::object i = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
  if (!i) throw py::error_already_set();
  const unsigned long long x = PyLong_AsUnsignedLongLong(i.ptr());
  const bool outside = PyErr_Occurred() != nullptr;  // negative or past 2^64 - 1
  if (outside) PyErr_Clear();
  if (outside || x < low) {
    throw ConfigError(fmt::format("{} = {} is out of range: must be in [{}, {}]", what,
                                  printable(py::str(i).cast<std::string>().substr(0, 40)), low, kHigh));
  }
  return x;
}

py::dict deep_copy(const py::dict& d) { return py::module_::import("copy").attr("deepcopy")(d).cast<py::dict>(); }

std::string toml_key(const py::handle& key, std::string_view what) {
  if (!py::isinstance<py::str>(key)) throw ConfigError(fmt::format("{}: {} is not a parameter name", what, shown(key)));
  const auto k = key.cast<std::string>();
  const bool bare = !k.empty() && std::all_of(k.begin(), k.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
  if (!bare) throw ConfigError(fmt::format("{}: \"{}\" is not a parameter name", what, printable(k)));
  return k;
}

std::string toml_value(const py::handle& v, std::string_view what) {
  if (PyBool_Check(v.ptr())) return v.cast<bool>() ? "true" : "false";
  if (is_integer(v)) {
    int overflow = 0;
    const long long x = integer_value(v, overflow);
    if (overflow == 0) return std::to_string(x);
    // Past 64 bits, which a TOML integer cannot hold: as a float, which a number's reader then finds out
    // of its range (and an integer's reader refuses as not an integer).
    const double d = PyLong_AsDouble(v.ptr());
    if (d == -1.0 && PyErr_Occurred() != nullptr) {
      PyErr_Clear();
      return overflow > 0 ? "inf" : "-inf";
    }
    return fmt::format("{:e}", d);
  }
  if (py::isinstance<py::float_>(v) || (PyNumber_Check(v.ptr()) != 0 && !PyComplex_Check(v.ptr()) &&
                                        !py::isinstance<py::str>(v) && py::hasattr(v, "__float__"))) {
    const double x = PyFloat_AsDouble(v.ptr());
    if (x == -1.0 && PyErr_Occurred() != nullptr) throw py::error_already_set();
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    // A float stays a float in TOML ("1.0", not "1"), so an integer key refuses it as the file reader does.
    std::string text = fmt::format("{}", x);
    if (text.find_first_of(".eE") == std::string::npos) text += ".0";
    return text;
  }
  if (py::isinstance<py::str>(v)) {
    std::string out = "\"";
    for (char c : v.cast<std::string>()) {
      const auto u = static_cast<unsigned char>(c);
      if (c == '"' || c == '\\') {
        out += '\\';
        out += c;
      } else if (u < 0x20 || u == 0x7f) {
        out += fmt::format("\\u{:04x}", u);
      } else {
        out += c;
      }
    }
    return out + "\"";
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    std::string out = "[";
    bool first = true;
    for (const py::handle item : v) {
      if (!first) out += ", ";
      out += toml_value(item, what);
      first = false;
    }
    return out + "]";
  }
  if (py::isinstance<py::dict>(v)) {
    std::string out = "{ ";
    bool first = true;
    for (auto item : v.cast<py::dict>()) {
      if (!first) out += ", ";
      out += toml_key(item.first, what) + " = " + toml_value(item.second, what);
      first = false;
    }
    return out + " }";
  }
  throw ConfigError(fmt::format("{}: expected a number, a bool, a string, a list or a dict, got {}", what, shown(v)));
}

std::string without_lines(std::string_view message, std::string_view source) {
  std::string out;
  std::size_t at = 0;
  while (true) {
    const std::size_t found = message.find(source, at);
    if (found == std::string_view::npos || source.empty()) break;
    std::size_t end = found + source.size();
    out.append(message.substr(at, end - at));
    // ":12" and ":12:5" after the source: a line and a column of the generated text.
    for (int part = 0; part < 2; ++part) {
      std::size_t digits = end + 1;
      while (digits < message.size() && message[digits] >= '0' && message[digits] <= '9') ++digits;
      if (end < message.size() && message[end] == ':' && digits > end + 1) {
        end = digits;
      } else {
        break;
      }
    }
    at = end;
  }
  out.append(message.substr(at));
  return out;
}

Config table_config(const std::string& table, const py::dict& values, const std::string& source) {
  std::ostringstream toml;
  toml << "[" << table << "]\n";
  for (auto item : values) {
    const std::string key = toml_key(item.first, source);
    toml << key << " = " << toml_value(item.second, fmt::format("{}: {}.{}", source, table, key)) << "\n";
  }
  return Config::from_string(toml.str(), source);
}

}  // namespace soc::python
