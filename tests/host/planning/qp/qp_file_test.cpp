#include "planning/qp/qp_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "support/qp_generators.hpp"

namespace hri::qp {
namespace {

TEST(QpFile, RoundTripKeepsEveryNumberAndInfiniteBounds) {
  std::mt19937 rng(1);
  auto k = test::makeKnownSolutionQp({.n = 6, .m = 9, .active_rows = 2}, rng);
  k.problem.lb[0] = -kInfinity;
  const std::string dir = testing::TempDir() + "/qp_file_rt";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + qpFileName(1);
  ASSERT_EQ(writeQpFile(path, k.problem), "");
  const QpFileResult r = readQpFile(path);
  ASSERT_TRUE(r.problem) << r.error;
  EXPECT_EQ(r.problem->H, k.problem.H);
  EXPECT_EQ(r.problem->g, k.problem.g);
  EXPECT_EQ(r.problem->A, k.problem.A);
  EXPECT_EQ(r.problem->lbA, k.problem.lbA);
  EXPECT_EQ(r.problem->ubA, k.problem.ubA);
  EXPECT_EQ(r.problem->lb, k.problem.lb);
  EXPECT_EQ(r.problem->ub, k.problem.ub);
  std::string err;
  const auto files = listQpFiles(dir, err);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(err, "");
}

TEST(QpFile, NullAndHugeNumbersAreInfiniteBounds) {
  const auto r = parseQpJson(
      R"({"n":1,"m":1,"H":[2],"g":[1],"A":[1],"lbA":[null],"ubA":[1e30],"lb":[-1e20],"ub":[null]})",
      "inline");
  ASSERT_TRUE(r.problem) << r.error;
  EXPECT_EQ(r.problem->lbA[0], -kInfinity);
  EXPECT_EQ(r.problem->ubA[0], kInfinity);
  EXPECT_EQ(r.problem->lb[0], -kInfinity);
  EXPECT_EQ(r.problem->ub[0], kInfinity);
}

struct BrokenCase {
  const char* json;
  const char* expected;  // substring of the error
};

TEST(QpFile, BrokenFilesNameTheKeyAndTheProblem) {
  const BrokenCase cases[] = {
      {"{not json", "not valid JSON"},
      {"[1,2]", "expected a JSON object"},
      {R"({"m":0,"H":[1],"g":[0],"A":[],"lbA":[],"ubA":[],"lb":[0],"ub":[1]})", "missing key 'n'"},
      {R"({"n":-1,"m":0})", "key 'n'"},
      {R"({"n":2,"m":0,"H":[1,0,0],"g":[0,0],"A":[],"lbA":[],"ubA":[],"lb":[0,0],"ub":[1,1]})",
       "key 'H': expected 4 numbers, got 3"},
      {R"({"n":1,"m":0,"H":[null],"g":[0],"A":[],"lbA":[],"ubA":[],"lb":[0],"ub":[1]})",
       "key 'H': entry 0 is null"},
      {R"({"n":1,"m":0,"H":[1],"g":["x"],"A":[],"lbA":[],"ubA":[],"lb":[0],"ub":[1]})",
       "key 'g': entry 0 is not a number"},
      {R"({"n":2,"m":0,"H":[1,2,0,1],"g":[0,0],"A":[],"lbA":[],"ubA":[],"lb":[0,0],"ub":[1,1]})",
       "not symmetric"},
      {R"({"n":1,"m":1,"H":[1],"g":[0],"A":[1],"lbA":[0],"lb":[0],"ub":[1]})", "missing key 'ubA'"},
  };
  for (const auto& c : cases) {
    const auto r = parseQpJson(c.json, "case.json");
    EXPECT_FALSE(r.problem) << c.json;
    EXPECT_NE(r.error.find("case.json: "), std::string::npos) << r.error;
    EXPECT_NE(r.error.find(c.expected), std::string::npos) << r.error;
  }
  EXPECT_NE(readQpFile("/nonexistent/qp.json").error.find("cannot open"), std::string::npos);
  std::string err;
  EXPECT_TRUE(listQpFiles("/nonexistent/dir", err).empty());
  EXPECT_NE(err.find("no such file"), std::string::npos);
}

TEST(QpFile, ShippedExamplesLoad) {
  std::string err;
  const auto files = listQpFiles(std::string(HRI_SOURCE_DIR) + "/tests/data/qp/mpc-n70", err);
  ASSERT_FALSE(files.empty()) << err;
  for (const auto& f : files) {
    const auto r = readQpFile(f);
    ASSERT_TRUE(r.problem) << r.error;
    EXPECT_EQ(r.problem->n(), 70);
  }
}

}  // namespace
}  // namespace hri::qp
