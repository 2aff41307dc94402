// The database: the plan, answers (upsert, one transaction each, survive reopening), trials.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include "study/study_db.hpp"
#include "study/study_design.hpp"
#include "study/study_plan.hpp"

namespace hri::study {
namespace {

std::string freshDb(const std::string& name) {
  const std::string path = testing::TempDir() + "/" + name + ".sqlite";
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
  return path;
}

TEST(StudyPlan, CodesFromTheSeedTokensNeverAndEveryBlockOfFourIsCounterbalanced) {
  const std::vector<Participant> a = makePlan(111, 7), b = makePlan(111, 7), c = makePlan(111, 8);
  ASSERT_EQ(a.size(), 111u);
  std::set<std::string> codes, tokens;
  const std::regex hex("[0-9a-f]{32}");
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].code, b[i].code);
    EXPECT_EQ(a[i].order, b[i].order);
    EXPECT_NE(a[i].token, b[i].token);  // tokens are not reproducible from the seed
    EXPECT_TRUE(std::regex_match(a[i].token, hex)) << a[i].token;
    codes.insert(a[i].code);
    tokens.insert(a[i].token);
  }
  EXPECT_EQ(codes.size(), 111u);
  EXPECT_EQ(tokens.size(), 111u);
  EXPECT_NE(a[0].code, c[0].code);
  const auto square = balancedLatinSquare();
  for (std::size_t block = 0; block + 4 <= a.size(); block += 4) {
    std::set<int> rows;
    for (std::size_t i = block; i < block + 4; ++i) {
      rows.insert(a[i].latin_row);
      for (int slot = 0; slot < 4; ++slot) {
        EXPECT_EQ(a[i].order[slot], kConditions[square[a[i].latin_row][slot]].code);
      }
    }
    EXPECT_EQ(rows.size(), 4u) << "block at " << block;
  }
}

TEST(StudyDb, PlanAnswersAndTrialsSurviveReopening) {
  const std::string path = freshDb("db_reopen");
  const std::vector<Participant> plan = makePlan(5, 1);
  {
    std::string error;
    auto db = StudyDb::open(path, error);
    ASSERT_TRUE(db) << error;
    ASSERT_TRUE(db->addParticipants(plan, error)) << error;
    ASSERT_TRUE(db->setAnswer(plan[0].code, "DN", "tlx_effort", 30, error)) << error;
    ASSERT_TRUE(db->setAnswer(plan[0].code, "DN", "tlx_effort", 45, error)) << error;  // changed
    ASSERT_TRUE(db->setAnswer(plan[1].code, "AF", "strong_weak", 2, error)) << error;
    ASSERT_TRUE(db->startTrial(plan[0].code, "DN", "simulation", error)) << error;
  }
  std::string error;
  auto db = StudyDb::open(path, error);
  ASSERT_TRUE(db) << error;
  const std::vector<Participant> read = db->participants();
  ASSERT_EQ(read.size(), 5u);
  EXPECT_EQ(read[3].code, plan[3].code);
  EXPECT_EQ(read[3].order, plan[3].order);
  EXPECT_EQ(db->participantByToken(plan[2].token)->code, plan[2].code);
  EXPECT_FALSE(db->participantByToken("0123456789abcdef0123456789abcdef"));
  EXPECT_FALSE(db->participantByToken(""));
  const std::vector<Answer> a0 = db->answers(plan[0].code);
  ASSERT_EQ(a0.size(), 1u);
  EXPECT_EQ(a0[0].value, 45);
  EXPECT_EQ(db->allAnswers().size(), 2u);
  // The server that ran the trial is gone: a new one marks it failed so it can be run again.
  EXPECT_EQ(db->failStaleTrials(), 1);
  EXPECT_EQ(db->trials(plan[0].code)[0].status, "failed");
  EXPECT_TRUE(db->startTrial(plan[0].code, "DN", "simulation", error)) << error;
}

TEST(StudyDb, OneTrialAtATimeAndADoneTrialIsNotRunAgain) {
  const std::string path = freshDb("db_trials");
  std::string error;
  auto db = StudyDb::open(path, error);
  ASSERT_TRUE(db) << error;
  const std::vector<Participant> plan = makePlan(2, 3);
  ASSERT_TRUE(db->addParticipants(plan, error));
  ASSERT_TRUE(db->startTrial(plan[0].code, "DN", "simulation", error)) << error;
  EXPECT_FALSE(db->startTrial(plan[1].code, "AF", "simulation", error));
  EXPECT_NE(error.find("still running"), std::string::npos) << error;
  Trial t{plan[0].code, "DN", "done", "simulation", 0, "", "", "{\"x\":1}", "t,v\n0,1\n", "ok"};
  ASSERT_TRUE(db->finishTrial(t, error)) << error;
  EXPECT_FALSE(db->startTrial(plan[0].code, "DN", "simulation", error));
  EXPECT_NE(error.find("already done"), std::string::npos) << error;
  const std::vector<Trial> stored = db->trials(plan[0].code, true);
  ASSERT_EQ(stored.size(), 1u);
  EXPECT_EQ(stored[0].report_json, "{\"x\":1}");
  EXPECT_EQ(stored[0].log_csv, "t,v\n0,1\n");
  EXPECT_TRUE(db->startTrial(plan[1].code, "AF", "simulation", error)) << error;
}

TEST(StudyDb, AFailedBatchWritesNothing) {
  const std::string path = freshDb("db_batch");
  std::string error;
  auto db = StudyDb::open(path, error);
  ASSERT_TRUE(db) << error;
  std::vector<Participant> plan = makePlan(3, 4);
  plan[2].code = plan[0].code;  // duplicate primary key in the same batch
  EXPECT_FALSE(db->addParticipants(plan, error));
  EXPECT_TRUE(db->participants().empty());
  // An answer for a participant that does not exist violates the foreign key: not stored.
  EXPECT_FALSE(db->setAnswers({{"P-NOBODY", "DN", "tlx_effort", 5, ""}}, error));
  EXPECT_TRUE(db->allAnswers().empty());
}

TEST(StudyDb, ANonStudyFileIsRefusedWithItsName) {
  const std::string path = testing::TempDir() + "/not_a_db.sqlite";
  {
    FILE* f = std::fopen(path.c_str(), "w");
    std::fputs("this is not sqlite, but long enough to be read as a header...........\n", f);
    std::fclose(f);
  }
  std::string error;
  EXPECT_FALSE(StudyDb::open(path, error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
}

}  // namespace
}  // namespace hri::study
