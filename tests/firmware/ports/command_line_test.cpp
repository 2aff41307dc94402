// The heap-free flag parser of the Linux firmware programs (hri-executor): forms, every error
// naming the flag, and no allocation while parsing.
#include "firmware/ports/linux/command_line.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"

namespace hri::firmware::linux_port {
namespace {

struct Parsed {
  char name[8] = {};
  double rate = 0;
  int level = 3;
  bool verbose = false;
};

struct Parser {
  Parsed p;
  FlagSpec flags[5] = {
      FlagSpec::string("--name", "N", p.name, "a short name"),
      FlagSpec::real("--rate", "HZ", &p.rate, 1, 1000, "a rate"),
      FlagSpec::whole("--level", "L", &p.level, -2, 9, "a level"),
      FlagSpec::toggle("--verbose", &p.verbose, "say more"),
      FlagSpec::removed("--old", "use --name instead"),
  };
  char error[256] = {};
  ParseStatus parse(std::vector<std::string> args) {
    args.insert(args.begin(), "prog");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    return parseFlags(static_cast<int>(argv.size()), argv.data(), flags, 5, error, sizeof error);
  }
};

TEST(CommandLine, BothValueFormsAndSwitches) {
  Parser x;
  ASSERT_EQ(x.parse({"--name", "abc", "--rate=12.5", "--level", "-2", "--verbose"}),
            ParseStatus::kOk)
      << x.error;
  EXPECT_STREQ(x.p.name, "abc");
  EXPECT_EQ(x.p.rate, 12.5);
  EXPECT_EQ(x.p.level, -2);
  EXPECT_TRUE(x.p.verbose);
  EXPECT_TRUE(x.flags[0].given);
  Parser y;
  ASSERT_EQ(y.parse({}), ParseStatus::kOk);
  EXPECT_EQ(y.p.level, 3);  // defaults untouched
  EXPECT_FALSE(y.flags[0].given);
  EXPECT_EQ(y.parse({"--rate", "5", "-h"}), ParseStatus::kHelp);
  EXPECT_EQ(y.parse({"--help"}), ParseStatus::kHelp);
}

TEST(CommandLine, ErrorsNameTheFlag) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--nam", "x"}, "unknown flag '--nam'"},
      {{"-n"}, "unexpected argument '-n'"},
      {{"--name"}, "--name needs a value (N)"},
      {{"--name="}, "--name needs a value (N)"},
      {{"--name", "--verbose"}, "--name needs a value (N)"},
      {{"--name", "12345678"}, "--name: '12345678' is longer than 7 characters"},
      {{"--rate", "1e9"}, "--rate: 1e9 is out of range [1, 1000]"},
      {{"--rate", "12Hz"}, "--rate: '12Hz' is not a number"},
      {{"--rate", "inf"}, "--rate: 'inf' is not a number"},
      {{"--level", "0x3"}, "--level: '0x3' is not an integer"},
      {{"--level", "99999999999999999999"}, "--level: '99999999999999999999' is not an integer"},
      {{"--level", "10"}, "--level: 10 is out of range [-2, 9]"},
      {{"--verbose=1"}, "--verbose takes no value (got '1')"},
      {{"--verbose", "--verbose"}, "--verbose given more than once"},
      {{"--old", "x"}, "--old: use --name instead"},
  };
  for (const auto& [args, message] : cases) {
    Parser x;
    EXPECT_EQ(x.parse(args), ParseStatus::kBadInput) << message;
    EXPECT_EQ(std::string(x.error), message);
  }
}

TEST(CommandLine, ParsingAllocatesNothing) {
  Parser x;
  std::string a0 = "prog", a1 = "--name=abc", a2 = "--rate", a3 = "20", a4 = "--bogus";
  char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), a4.data()};
  hri::test::ScopedAllocationCounter counter;
  const ParseStatus ok = parseFlags(4, argv, x.flags, 5, x.error, sizeof x.error);
  const ParseStatus bad = parseFlags(5, argv, x.flags, 5, x.error, sizeof x.error);
  EXPECT_EQ(counter.count().allocations, 0u);
  EXPECT_EQ(ok, ParseStatus::kOk);
  EXPECT_EQ(bad, ParseStatus::kBadInput);
}

}  // namespace
}  // namespace hri::firmware::linux_port
