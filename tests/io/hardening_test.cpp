// Unit tests of the hardening: the quoting that strings reach gnuplot through, the
// patterns of names, labels and colours, input files with limits, the named tables
// of a configuration, the reach search of a very large body, a diverging Euler
// integrator, and the CSV writer's treatment of values with no value.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <thread>

#include <gtest/gtest.h>

#include "soc/core/error.hpp"
#include "soc/core/frustration.hpp"
#include "soc/envs/body.hpp"
#include "soc/io/config.hpp"
#include "soc/io/csv.hpp"
#include "soc/io/files.hpp"
#include "soc/io/names.hpp"
#include "soc/io/plot.hpp"
#include "support.hpp"

namespace soc {
namespace {

namespace fs = std::filesystem;

const auto scratch = testing::scratch_dir;
const auto message = testing::config_error;

// Every injection the hardening work found, and a few more: none may leave the literal.
const std::vector<std::string>& hostile_strings() {
  static const std::vector<std::string> s = {
      "#fff\nsystem \"touch PWNED\"",       // a newline ends the command
      "x'\nsystem 'touch PWNED'\n'",         // a quote, then a newline
      "a' . system(\"touch PWNED\") . 'b",  // a quote closes the literal
      "`touch PWNED`",                       // backquotes
      "@macro \\\\ \\'",                     // macros and backslashes
      std::string("nul\0byte", 8),           // a NUL
      "cr\rsystem 'touch PWNED'",            // a carriage return
  };
  return s;
}

TEST(GnuplotQuote, IsOneSingleQuotedLiteralWhateverTheText) {
  for (const std::string& text : hostile_strings()) {
    const std::string q = gnuplot_quote(text);
    ASSERT_GE(q.size(), 2u);
    EXPECT_EQ(q.front(), '\'');
    EXPECT_EQ(q.back(), '\'');
    for (char c : q) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 || c == 0x7f) << q;
    // Inside, every quote is doubled: the literal never ends early.
    const std::string inner = q.substr(1, q.size() - 2);
    for (std::size_t i = 0; i < inner.size(); ++i) {
      if (inner[i] == '\'') {
        ASSERT_TRUE(i + 1 < inner.size() && inner[i + 1] == '\'') << q;
        ++i;
      }
    }
  }
  EXPECT_EQ(gnuplot_quote("it's"), "'it''s'");
  EXPECT_EQ(gnuplot_quote("a\nb"), "'a b'");
}

TEST(GnuplotQuote, GnuplotPrintsTheTextAndRunsNothing) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path dir = scratch("gnuplot");
  std::string script = "set print 'printed.txt'\n";
  for (const std::string& text : hostile_strings()) script += "print " + gnuplot_quote(text) + "\n";
  ASSERT_TRUE(run_gnuplot(dir, "inject", script));
  EXPECT_FALSE(fs::exists(dir / "PWNED"));
  std::ifstream in(dir / "printed.txt");
  std::string line;
  std::size_t lines = 0;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, hostile_strings().size());  // one line each: no string became two commands
}

TEST(Names, FollowTheirDocumentedPatterns) {
  for (const char* good : {"frustration", "annealed-0.05", "dyna-q+", "nine_months", "M1", "a"}) {
    EXPECT_TRUE(is_valid_text(good, TextKind::kName)) << good;
  }
  for (const std::string& bad : std::vector<std::string>{"", "-x", ".hidden", "a b", "a/b", "/../../x", "x'y", "a\nb", "a\"b",
                                std::string(49, 'a')}) {
    EXPECT_FALSE(is_valid_text(bad, TextKind::kName)) << bad;
  }
  EXPECT_TRUE(is_valid_text("12 months, walking (with help)", TextKind::kLabel));
  EXPECT_FALSE(is_valid_text("a\tb", TextKind::kLabel));
  EXPECT_FALSE(is_valid_text(std::string(81, 'x'), TextKind::kLabel));
  for (const char* good : {"#c0392b", "#80c0392b", "dark-red", "black"}) EXPECT_TRUE(is_valid_text(good, TextKind::kColour));
  for (const char* bad : {"#fff", "#gggggg", "Red", "rgb 'red'", "#fff\nsystem"}) {
    EXPECT_FALSE(is_valid_text(bad, TextKind::kColour)) << bad;
  }
  EXPECT_EQ(printable("a\nb\\"), "a\\x0ab\\x5c");
}

TEST(InputFiles, OnlyRegularFilesWithinTheLimit) {
  const fs::path dir = scratch("files");
  std::ofstream(dir / "small.txt") << "hello";
  EXPECT_EQ(read_input_file(dir / "small.txt"), "hello");
  EXPECT_NE(message([&] { read_input_file(dir / "small.txt", "the file", 4); }).find("has 5 bytes"), std::string::npos);
  EXPECT_NE(message([&] { read_input_file("/dev/zero", "the file"); }).find("is not a regular file"), std::string::npos);
  EXPECT_NE(message([&] { read_input_file(dir, "the file"); }).find("is not a regular file"), std::string::npos);
  EXPECT_NE(message([&] { read_input_file(dir / "missing", "the file"); }).find("cannot open"), std::string::npos);
  // A FIFO with no writer: refused at once, not waited on.
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_NE(message([&] { read_input_file(dir / "fifo", "the file"); }).find("is not a regular file"), std::string::npos);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

// The manifest's hashes: SHA-256 known answers (FIPS 180-2, appendix B), and the input files a
// configuration names, in order, without repeats.
TEST(Provenance, Sha256AndTheInputFilesOfAConfiguration) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  const fs::path dir = scratch("provenance");
  std::ofstream(dir / "c.toml") << "[maze]\nlayouts = [\"a.txt\", \"b.txt\", \"a.txt\"]\n";
  Config c = Config::from_file(dir / "c.toml");
  c.root().section("maze").paths("layouts", {});
  const std::vector<fs::path> inputs = c.input_files();
  ASSERT_EQ(inputs.size(), 3u);
  EXPECT_EQ(inputs[0], dir / "c.toml");
  EXPECT_EQ(inputs[1].filename(), "a.txt");
  EXPECT_EQ(inputs[2].filename(), "b.txt");
}

constexpr const char* kAgents = R"(
[agents."annealed-0.05"]
temperature = "annealed"
[agents.frustration]
temperature = "frustration"
)";

TEST(NamedTables, ATableOnlySetCreatesMustSayWhatItIs) {
  {
    Config c = Config::from_string(kAgents, "a.toml");
    c.set("agents.frustraton.floor=0.1");
    const std::string m = message([&] { (void)c.root().section("agents").named_tables("agent", {"temperature", "type"}); });
    EXPECT_EQ(m, "--set: no agent named \"frustraton\"; agents are: annealed-0.05, frustration; did you mean "
                 "\"frustration\"? A new agent must give its temperature or type.");
  }
  {
    Config c = Config::from_string(kAgents, "a.toml");
    c.set("agents.annealed-0.05.floor=0.1");  // unquoted: the table "annealed-0" with a sub-table "05"
    const std::string m = message([&] { (void)c.root().section("agents").named_tables("agent", {"temperature", "type"}); });
    EXPECT_NE(m.find("no agent named \"annealed-0\""), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean \"annealed-0.05\"?"), std::string::npos) << m;
    EXPECT_NE(m.find("--set 'agents.\"annealed-0.05\".KEY=VALUE'"), std::string::npos) << m;
  }
  {
    Config c = Config::from_string(kAgents, "a.toml");
    c.set("agents.greedy.temperature=\"constant\"");  // a new agent that says what it is
    c.set("agents.frustration.floor=0.2");            // and an existing one changed
    EXPECT_EQ(c.root().section("agents").named_tables("agent", {"temperature", "type"}),
              (std::vector<std::string>{"annealed-0.05", "frustration", "greedy"}));
  }
}

TEST(NamedTables, NamesAreCheckedWhereTheyAreRead) {
  Config c = Config::from_string("[agents.\"a/b\"]\ntemperature = \"constant\"\n", "n.toml");
  EXPECT_EQ(message([&] { (void)c.root().section("agents").table_keys(); }),
            std::string("n.toml:1: [agents.\"a/b\"]: the name \"a/b\" is not allowed: ") +
                std::string(text_rule(TextKind::kName)));
}

TEST(Magnitudes, EveryNumberIsBoundedWhateverItsRange) {
  Config c = Config::from_string("x = 1e308\ny = -2e6\nz = 1e6\n", "m.toml");
  EXPECT_EQ(message([&] { c.root().number("x", 0.0, Range::at_least(0.0)); }),
            "m.toml:1: x = 1e+308 is out of range: must be >= 0 (and at most 1e+06)");
  EXPECT_EQ(message([&] { c.root().number("y", 0.0); }),
            "m.toml:2: y = -2000000 is out of range: must be a number of magnitude at most 1e+06");
  EXPECT_EQ(c.root().number("z", 0.0), 1e6);
}

TEST(Body, TheReachOfAVeryLargeBodyIsFoundQuickly) {
  // The bisection used to run until its interval was below 1e-10 cm, which never
  // happens where neighbouring doubles are further apart than that (above ~10^6 cm).
  BodyParams p;
  p.forearm = 2e6;
  const auto start = std::chrono::steady_clock::now();
  const double reach = Body(p).max_reach();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  EXPECT_GT(reach, 1e6);
  EXPECT_TRUE(Body(p).solve_distance(reach).reached());
  EXPECT_FALSE(Body(p).solve_distance(reach + 1.0).reached());
}

TEST(Frustration, AnEulerIntegratorThatWouldDivergeIsRefused) {
  EXPECT_NO_THROW(Frustration({.leak = 2.0, .dt = 1.0, .scheme = IntegrationScheme::kEuler}));
  try {
    Frustration({.leak = 3.0, .dt = 1.0, .scheme = IntegrationScheme::kEuler});
    FAIL() << "leak * dt = 3 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("leak * dt <= 2"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(Frustration({.leak = 3.0, .dt = 1.0, .scheme = IntegrationScheme::kExact}));
}

TEST(CsvWriter, NoValueIsAnEmptyFieldAndAnInfinityIsABug) {
  const fs::path dir = scratch("csv");
  {
    CsvWriter w(dir / "t.csv", {"a", "b"});
    w.row(std::nan(""), 1.5);
    EXPECT_THROW(w.row(std::numeric_limits<double>::infinity(), 1.0), std::logic_error);
    w.close();
  }
  std::ifstream in(dir / "t.csv");
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(row, ",1.5");
}

}  // namespace
}  // namespace soc
