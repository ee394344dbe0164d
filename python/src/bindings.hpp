#pragma once
// The soc Python module (_soc), one file per area; each defines its init_* function.
// The docstrings written here are the only copy of the Python API's documentation:
// docs/python.md is generated from them (scripts/python_docs.py).
#include <pybind11/pybind11.h>

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "soc/core/error.hpp"
#include "soc/io/config.hpp"

namespace soc::python {

void init_core(pybind11::module_& m);
void init_agents(pybind11::module_& m);
void init_envs(pybind11::module_& m);
void init_experiments(pybind11::module_& m);

/// An integer argument as Python passed it, unconverted (a signature shows it as `int`): every
/// binding that takes an index, a count or a seed takes an Int and checks it with in() or seed(), so
/// that a value of another type or out of range is one error, soc.ConfigError, naming the argument
/// and its range (not pybind11's "incompatible function arguments", an IndexError or an overflow).
struct Int {
  pybind11::object value;
  /// The value, an integer (a Python int, a NumPy integer, anything with __index__; not a bool, not
  /// a float) in [low, high]. Otherwise soc.ConfigError: "<what>: expected an integer, got float 2.5",
  /// "<what> = 7 is out of range: must be in [0, 4]".
  [[nodiscard]] std::int64_t in(std::string_view what, std::int64_t low, std::int64_t high) const;
  /// in() for an int: [low, INT_MAX].
  [[nodiscard]] int in_int(std::string_view what, int low, int high = std::numeric_limits<int>::max()) const {
    return static_cast<int>(in(what, low, high));
  }
  /// A 64-bit seed, key or count: an integer in [low, 2^64 - 1].
  [[nodiscard]] std::uint64_t seed(std::string_view what, std::uint64_t low = 0) const;
};

/// A real-number argument as Python passed it, unconverted (a signature shows it as `float`): a
/// Python int or float, a NumPy number, anything with __float__; not a bool (True is not 1.0 here),
/// not a string. get() refuses the rest with soc.ConfigError naming the argument ("observe: reward:
/// expected a number, got str 'x'"), not pybind11's "incompatible function arguments".
struct Real {
  pybind11::object value;
  [[nodiscard]] double get(std::string_view what) const;
};

/// A yes/no argument: a Python bool or a NumPy bool and nothing else (0.3 is not True, as pybind11's
/// own conversion would have it). get() refuses the rest with soc.ConfigError naming the argument.
struct Flag {
  pybind11::object value;
  [[nodiscard]] bool get(std::string_view what) const;
};

/// A Python dict as the TOML table [table] of a Config, read as a configuration file is: the values
/// may be numbers, bools, strings, lists and dicts of them, the keys bare names. `source` names the
/// call in the errors (soc.ConfigError), which name the key (table.key) and its valid range.
Config table_config(const std::string& table, const pybind11::dict& values, const std::string& source);

/// `message` (of a Config made from text named `source`) without the line numbers of that text: the
/// text was made from a Python call, and its lines are nowhere to be seen.
std::string without_lines(std::string_view message, std::string_view source);

/// `read(section)` over table_config(table, values, source), then the check that every key was read;
/// errors without the generated text's line numbers ("ReachingEnv(body): body.torso = ...").
template <class Read>
auto read_table(const std::string& table, const pybind11::dict& values, const std::string& source, Read&& read) {
  try {
    Config config = table_config(table, values, source);
    auto out = read(config.root().section(table));
    config.check_unknown();
    return out;
  } catch (const ConfigError& e) {
    throw ConfigError(without_lines(e.what(), source));
  }
}

/// A deep copy of an argument dict (copy.deepcopy), which the caller's later changes do not reach: what
/// a pickle records of the arguments an object was made with.
pybind11::dict deep_copy(const pybind11::dict& d);

/// A keyword name as a bare TOML key (so that it can add no TOML of its own); `what` begins the error.
std::string toml_key(const pybind11::handle& key, std::string_view what);
/// A Python value as TOML (numbers, bools, strings, lists, dicts as inline tables); `what` begins the error.
std::string toml_value(const pybind11::handle& value, std::string_view what);

}  // namespace soc::python

namespace pybind11::detail {
/// soc::python::Int, Real and Flag: any Python object, passed on unconverted (the binding checks it
/// with in(), get()); a signature shows the type the argument should have.
template <class T, class Name>
struct unconverted_caster {
  PYBIND11_TYPE_CASTER(T, Name::text);
  bool load(handle src, bool /*convert*/) {
    if (!src) return false;
    value.value = reinterpret_borrow<object>(src);
    return true;
  }
  static handle cast(const T& v, return_value_policy /*policy*/, handle /*parent*/) { return v.value.inc_ref(); }
};
struct int_name {
  static constexpr auto text = const_name("int");
};
struct float_name {
  static constexpr auto text = const_name("float");
};
struct bool_name {
  static constexpr auto text = const_name("bool");
};
template <>
struct type_caster<soc::python::Int> : unconverted_caster<soc::python::Int, int_name> {};
template <>
struct type_caster<soc::python::Real> : unconverted_caster<soc::python::Real, float_name> {};
template <>
struct type_caster<soc::python::Flag> : unconverted_caster<soc::python::Flag, bool_name> {};
}  // namespace pybind11::detail
