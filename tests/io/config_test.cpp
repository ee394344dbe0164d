#include "soc/io/config.hpp"

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "soc/core/error.hpp"
#include "support.hpp"

namespace soc {
namespace {

const char* kDoc =
    "[maze]\n"            // line 1
    "cap = 5000\n"        // line 2
    "epochs = 140\n"      // line 3
    "name = \"m\"\n"      // line 4
    "[agents.\"annealed-0.05\"]\n"
    "floor = 0.05\n";     // line 6

const auto message = testing::config_error;

TEST(Config, ReadsValuesAndRecordsDefaults) {
  Config c = Config::from_string(kDoc, "t.toml");
  ConfigSection maze = c.root().section("maze");
  EXPECT_EQ(maze.integer("cap", 1, 1, 100000), 5000);
  EXPECT_EQ(maze.number("epochs", 1.0), 140.0);  // an integer is a number too
  EXPECT_EQ(maze.string("name", "x"), "m");
  EXPECT_EQ(maze.number("missing", 2.5), 2.5);
  EXPECT_EQ(c.root().section("agents").table_keys(), std::vector<std::string>{"annealed-0.05"});
  EXPECT_EQ(c.root().section("agents").section("annealed-0.05").number("floor", 1.0), 0.05);
  EXPECT_EQ(c.resolved()["maze"]["missing"], 2.5);
  EXPECT_EQ(c.resolved()["maze"]["cap"], 5000);
  EXPECT_EQ(c.resolved()["agents"]["annealed-0.05"]["floor"], 0.05);
  EXPECT_NO_THROW(c.check_unknown());
}

// --print-config writes each number in the shortest form that reads back to the same double
// (decay = 0.9, not toml++'s 0.90000000000000002), and touches nothing but values: not a key that
// looks like a number, not a table header, not a string.
TEST(Config, PrintedNumbersAreShortestAndReadBackBitForBit) {
  // Every value a configuration may hold lies within kMaxMagnitude (1e6) of 0.
  const std::vector<double> values = {0.9, 0.1 + 0.2, 1e-6, -1e6, 5e-324, 999999.99999999988, 100.0, 0.0, 123456.0,
                                      2.5e-300, 1.0 / 3.0};
  std::string doc = "[\"1e5\"]\nlabel = \"0.90000000000000002 = 1e5\"\nlist = [0.5, 1, 2.25]\nlong = [";
  std::vector<double> long_list;  // long enough for toml++ to print it on several lines
  for (int i = 1; i <= 40; ++i) {
    long_list.push_back(0.1 * i);
    doc += fmt::format("{}{:.17g}", i > 1 ? ", " : "", 0.1 * i);
  }
  doc += "]\n";
  for (std::size_t i = 0; i < values.size(); ++i) doc += fmt::format("v{} = {:.17g}\n", i, values[i]);
  Config c = Config::from_string(doc, "t.toml");
  ConfigSection t = c.root().section("1e5");
  EXPECT_EQ(t.string("label", ""), "0.90000000000000002 = 1e5");
  EXPECT_EQ(t.numbers("list", {}), (std::vector<double>{0.5, 1.0, 2.25}));
  EXPECT_EQ(t.numbers("long", {}), long_list);
  const Range any{};
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(t.number(fmt::format("v{}", i), 0.0, any), values[i]);
  const std::string printed = c.resolved_toml();
  EXPECT_NE(printed.find("v0 = 0.9\n"), std::string::npos) << printed;
  EXPECT_NE(printed.find("v1 = 0.30000000000000004\n"), std::string::npos) << printed;
  EXPECT_NE(printed.find("v6 = 100.0\n"), std::string::npos) << printed;
  EXPECT_NE(printed.find("v7 = 0.0\n"), std::string::npos) << printed;
  EXPECT_NE(printed.find("[ 0.5, 1.0, 2.25 ]"), std::string::npos) << printed;
  EXPECT_NE(printed.find("long = [\n"), std::string::npos) << "the long list on several lines: " << printed;
  for (const double v : long_list) {  // every number shortest, on every line of the list
    const std::string long_form = fmt::format("{:.17g}", v);
    if (long_form != fmt::format("{}", v)) {
      EXPECT_EQ(printed.find(long_form, printed.find("long = [")), std::string::npos) << long_form;
    }
  }
  EXPECT_NE(printed.find("0.90000000000000002 = 1e5"), std::string::npos) << "a string is not touched: " << printed;
  EXPECT_NE(printed.find("1e5"), std::string::npos) << printed;
  Config again = Config::from_string(printed, "printed.toml");
  ConfigSection u = again.root().section("1e5");
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = u.number(fmt::format("v{}", i), 0.0, any);
    EXPECT_EQ(std::bit_cast<std::uint64_t>(v), std::bit_cast<std::uint64_t>(values[i])) << i << ": " << printed;
  }
  EXPECT_EQ(u.string("label", ""), "0.90000000000000002 = 1e5");
  EXPECT_EQ(u.numbers("list", {}), (std::vector<double>{0.5, 1.0, 2.25}));
  EXPECT_EQ(u.numbers("long", {}), long_list);
  EXPECT_EQ(again.resolved_toml(), printed);
}

TEST(Config, UnknownKeysAreListedWithTheValidOnes) {
  Config c = Config::from_string(kDoc, "t.toml");
  ConfigSection maze = c.root().section("maze");
  maze.integer("cap", 1, 1, 100000);
  maze.string("name", "x");
  c.root().section("agents").section("annealed-0.05").number("floor", 1.0);
  const std::string m = message([&] { c.check_unknown(); });
  EXPECT_NE(m.find("t.toml:3: unknown key maze.epochs; valid keys in [maze]: cap, name"), std::string::npos) << m;
}

// A key with no default that is absent is still a valid key (listed, and the nearest to a typo), and
// is not in the resolved configuration.
TEST(Config, OptionalKeysAreValidKeysWhenAbsent) {
  Config c = Config::from_string("[a]\nslowleak = 0.1\nleak = 1\n", "t.toml");
  ConfigSection a = c.root().section("a");
  EXPECT_EQ(a.optional_number("slow_leak"), std::nullopt);
  EXPECT_EQ(a.optional_number("leak"), 1.0);
  EXPECT_FALSE(c.resolved()["a"].contains("slow_leak"));
  const std::string m = message([&] { c.check_unknown(); });
  EXPECT_NE(m.find("t.toml:2: unknown key a.slowleak (did you mean slow_leak?); valid keys in [a]: leak, slow_leak"),
            std::string::npos)
      << m;
  Config d = Config::from_string("[a]\nslow_leak = -1\n", "t.toml");
  EXPECT_NE(message([&] { d.root().section("a").optional_number("slow_leak", Range::above(0.0)); })
                .find("t.toml:2: a.slow_leak = -1 is out of range"),
            std::string::npos);
}

TEST(Config, WrongTypesAndRangesNameKeyAndLine) {
  Config c = Config::from_string(kDoc, "t.toml");
  ConfigSection maze = c.root().section("maze");
  EXPECT_EQ(message([&] { maze.integer("name", 1, 0, 10); }), "t.toml:4: maze.name: expected an integer, got string \"m\"");
  EXPECT_EQ(message([&] { maze.integer("cap", 1, 1, 100); }),
            "t.toml:2: maze.cap = 5000 is out of range: must be in [1, 100]");
  ConfigSection agent = c.root().section("agents").section("annealed-0.05");
  EXPECT_EQ(message([&] { agent.number("floor", 1.0, Range::above(0.1)); }),
            "t.toml:6: agents.\"annealed-0.05\".floor = 0.05 is out of range: must be > 0.1 (and at most 1e+06)");
  EXPECT_EQ(message([&] { maze.string("name", "x", {"a", "b"}); }), "t.toml:4: maze.name: \"m\" is not one of: a, b");
}

TEST(Config, SetOverridesAndNamesItself) {
  Config c = Config::from_string(kDoc, "t.toml");
  c.set("maze.cap=10");
  c.set("agents.frustration.leak=0.5");
  c.set("agents.\"annealed-0.05\".floor=0.2");
  c.set("maze.name=bare_word");  // not TOML: taken as a string
  ConfigSection maze = c.root().section("maze");
  EXPECT_EQ(maze.integer("cap", 1, 1, 100000), 10);
  EXPECT_EQ(maze.string("name", ""), "bare_word");
  EXPECT_EQ(c.root().section("agents").section("frustration").number("leak", 1.0), 0.5);
  EXPECT_EQ(c.root().section("agents").section("annealed-0.05").number("floor", 1.0), 0.2);
  c.set("maze.cap=\"abc\"");
  EXPECT_EQ(message([&] { maze.integer("cap", 1, 1, 100000); }), "--set: maze.cap: expected an integer, got string \"abc\"");
  EXPECT_NE(message([&] { c.set("novalue"); }).find("--set expects key=value"), std::string::npos);
}

TEST(Config, ParseErrorsNameTheLine) {
  EXPECT_NE(message([] { Config::from_string("[maze]\ncap = = 3\n", "bad.toml"); }).find("bad.toml:2"),
            std::string::npos);
  EXPECT_NE(message([] { Config::from_file("/nonexistent/x.toml"); }).find("cannot open"), std::string::npos);
}

// Config::layer_file merges tables of named entries key by key (docs/model.md): one key of one
// entry, a new entry beside the others, another kind under an old name, replace = true.
TEST(Config, LayeringMergesNamedEntriesKeyByKey) {
  const std::filesystem::path dir = soc::testing::scratch_dir("layer");
  const auto layered = [&](const std::string& text) {
    std::ofstream(dir / "layer.toml") << text;
    Config c = Config::from_string(
        "[agents.a]\ntemperature = \"frustration\"\nleak = 1.0\nfloor = 0.001\n"
        "[agents.b]\ntemperature = \"constant\"\nvalue = 0.1\n[maze]\ncap = 5000\n",
        "base.toml");
    c.layer_file(dir / "layer.toml", {{"agents", {"type", "temperature"}}});
    return c;
  };
  const auto keys = [](Config& c, const std::string& agent) {
    std::vector<std::string> out;
    ConfigSection s = c.root().section("agents").section(agent);
    for (const char* k : {"temperature", "leak", "floor", "value"}) {
      if (s.has(k)) out.emplace_back(k);
    }
    return out;
  };
  {  // one key of one entry: the rest of a, and b, stay
    Config c = layered("[agents.a]\nleak = 0.5\n");
    EXPECT_EQ(c.root().section("agents").table_keys(), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(c.root().section("agents").section("a").number("leak", 0.0), 0.5);
    EXPECT_EQ(c.root().section("agents").section("a").number("floor", 0.0), 0.001);
    EXPECT_EQ(c.root().section("agents").section("a").string("temperature", ""), "frustration");
    EXPECT_EQ(c.root().section("maze").integer("cap", 0, 0, 10000), 5000);
  }
  {  // the same temperature spelled out is the same kind: a merge
    Config c = layered("[agents.a]\ntemperature = \"frustration\"\nfloor = 0.1\n");
    EXPECT_EQ(keys(c, "a"), (std::vector<std::string>{"temperature", "leak", "floor"}));
  }
  {  // a new entry beside the others
    Config c = layered("[agents.c]\ntemperature = \"constant\"\nvalue = 0.5\n");
    EXPECT_EQ(c.root().section("agents").table_keys(), (std::vector<std::string>{"a", "b", "c"}));
  }
  {  // another kind under an existing name replaces the entry whole
    Config c = layered("[agents.a]\ntemperature = \"constant\"\nvalue = 0.2\n");
    EXPECT_EQ(keys(c, "a"), (std::vector<std::string>{"temperature", "value"}));
  }
  {  // replace = true: the file's entries are the whole set; false: a merge
    Config c = layered("[agents]\nreplace = true\n[agents.c]\ntemperature = \"constant\"\n");
    EXPECT_EQ(c.root().section("agents").table_keys(), std::vector<std::string>{"c"});
    Config d = layered("[agents]\nreplace = false\n[agents.c]\ntemperature = \"constant\"\n");
    EXPECT_EQ(d.root().section("agents").table_keys(), (std::vector<std::string>{"a", "b", "c"}));
  }
  // A replace that is not a boolean names its file and line.
  EXPECT_NE(message([&] { layered("[agents]\n\nreplace = 1\n"); }).find("layer.toml:3: agents.replace: must be true"),
            std::string::npos)
      << message([&] { layered("[agents]\n\nreplace = 1\n"); });
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace soc
