// Every subcommand `strapbench --help` lists answers `--help` with its usage and exit 0, and `--version`
// names the build's SIMD width as the compiler sees it here (the test is built with the same -march).
#include <sstream>

#include "cli_fixture.hpp"
#include "strapbench/batch/soa.hpp"

namespace strapbench::cli_test {
namespace {

// The subcommand names of the top-level usage: its indented lines' first words. Reading them from the
// usage itself means a command added later is tested without anyone listing it here.
std::vector<std::string> listed_commands(const std::string& usage) {
  std::vector<std::string> names;
  std::istringstream in(usage);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("  ", 0) == 0 && line.size() > 2 && line[2] != ' ') {
      std::istringstream words(line);
      std::string name;
      words >> name;
      names.push_back(name);
    }
  return names;
}

TEST_F(Cli, EverySubcommandAnswersHelp) {
  const Result top = run("--help");
  ASSERT_EQ(top.code, 0) << top.err;
  const auto names = listed_commands(top.out);
  ASSERT_GE(names.size(), 7u) << top.out;
  for (const std::string& name : names) {
    const Result r = run(name + " --help");
    EXPECT_EQ(r.code, 0) << name << ": " << r.err;
    EXPECT_NE(r.out.find("usage: strapbench " + name), std::string::npos) << name << ":\n" << r.out;
    EXPECT_EQ(r.err, "") << name;
  }
  for (const char* gate : {"accuracy", "work", "speed"}) {
    const Result r = run(std::string("gate ") + gate + " --help");
    EXPECT_EQ(r.code, 0) << gate << ": " << r.err;
    EXPECT_NE(r.out.find("usage:"), std::string::npos) << gate;
  }
  // Without a command: the usage on stderr and exit 2, not 0.
  const Result none = run("");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.err.find("usage: strapbench COMMAND"), std::string::npos);
}

TEST_F(Cli, VersionNamesTheVersionAndTheBuildsLanes) {
  const Result r = run("--version");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("strapbench 0.", 0), 0u) << r.out;
  EXPECT_NE(r.out.find(std::to_string(batch::kPack) + " doubles per pack"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("-march="), std::string::npos) << r.out;
}

}  // namespace
}  // namespace strapbench::cli_test
