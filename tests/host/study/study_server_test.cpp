// The web application over real HTTP (cpp-httplib client): a page token gives one participant's
// data only; answers are checked and committed before the reply; trials run in the planned order
// as child processes (`hri sim`) and their report and log land in the database.
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "study/study_db.hpp"
#include "study/study_design.hpp"
#include "study/study_plan.hpp"
#include "study/study_server.hpp"

namespace hri::study {
namespace {

using nlohmann::json;

class StudyServerTest : public testing::Test {
 protected:
  void SetUp() override {
    path_ = testing::TempDir() + "/server_test.sqlite";
    for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path_ + s);
    std::string error;
    auto db = StudyDb::open(path_, error);
    ASSERT_TRUE(db) << error;
    plan_ = makePlan(2, 11);
    key_ = randomToken();
    ASSERT_TRUE(db->setMeta("experimenter_key", key_, error));
    ASSERT_TRUE(db->addParticipants(plan_, error)) << error;
    ServeSettings s;
    s.port = 0;
    s.trial.hri_exe = HRI_CLI;
    s.trial.duration_s = 1.0;
    s.trial.work_dir = testing::TempDir() + "/server_test_trials";
    server_ = std::make_unique<StudyServer>(std::move(db), s);
    port_ = server_->bind(error);
    ASSERT_GT(port_, 0) << error;
    thread_ = std::thread([this] { server_->serve(); });
    client_ = std::make_unique<httplib::Client>("127.0.0.1", port_);
  }
  void TearDown() override {
    if (server_) server_->stop();
    if (thread_.joinable()) thread_.join();
  }
  httplib::Result post(const std::string& url, const json& body) {
    return client_->Post(url.c_str(), body.dump(), "application/json");
  }
  json get(const std::string& url) {
    auto r = client_->Get(url.c_str());
    EXPECT_TRUE(r);
    return r && r->status == 200 ? json::parse(r->body) : json();
  }
  // Runs the participant's next trial to completion (a 1 s simulation in a child process).
  void runTrial(const Participant& p, int slot) {
    auto r = post("/api/e/" + key_ + "/trial", {{"code", p.code}, {"slot", slot}});
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 202) << r->body;
    for (int i = 0; i < 600; ++i) {
      const json s = get("/api/e/" + key_ + "/state");
      if (s["running"].is_null()) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    FAIL() << "trial did not finish";
  }
  std::vector<Answer> storedAnswers(const std::string& code) {
    std::string error;
    auto db = StudyDb::open(path_, error);  // a second connection: what is on disk
    return db ? db->answers(code) : std::vector<Answer>{};
  }
  std::string path_, key_;
  std::vector<Participant> plan_;
  std::unique_ptr<StudyServer> server_;
  std::thread thread_;
  int port_ = 0;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(StudyServerTest, PagesNeedTheirSecret) {
  EXPECT_EQ(client_->Get(("/e/" + key_).c_str())->status, 200);
  EXPECT_EQ(client_->Get(("/p/" + plan_[0].token).c_str())->status, 200);
  const std::string guess(32, 'a');
  EXPECT_EQ(client_->Get(("/e/" + guess).c_str())->status, 404);
  EXPECT_EQ(client_->Get(("/p/" + guess).c_str())->status, 404);
  EXPECT_EQ(client_->Get(("/api/p/" + guess + "/state").c_str())->status, 404);
  EXPECT_EQ(client_->Get(("/api/e/" + plan_[0].token + "/state").c_str())->status, 404);
  // A participant's state names only that participant and no condition (blind to condition).
  const std::string body = client_->Get(("/api/p/" + plan_[0].token + "/state").c_str())->body;
  EXPECT_NE(body.find(plan_[0].code), std::string::npos);
  EXPECT_EQ(body.find(plan_[1].code), std::string::npos);
  EXPECT_EQ(body.find(plan_[1].token), std::string::npos);
  for (const char* c : {"\"DN\"", "\"DF\"", "\"AN\"", "\"AF\""}) {
    EXPECT_EQ(body.find(c), std::string::npos) << c;
  }
}

TEST_F(StudyServerTest, AnswersAreCheckedCommittedAndOnlyTheTokensOwn) {
  const Participant &a = plan_[0], &b = plan_[1];
  const std::string api = "/api/p/" + a.token + "/answer";
  // Before its trial a form is closed.
  auto r = post(api, {{"form", "1"}, {"item", "tlx_effort"}, {"value", 40}});
  EXPECT_EQ(r->status, 409) << r->body;
  runTrial(a, 0);
  r = post(api, {{"form", "1"}, {"item", "tlx_effort"}, {"value", 40}});
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_EQ(json::parse(r->body)["missing"].size(), 15u);
  // Naming the other participant in the body changes nothing: the token decides.
  r = post(api, {{"form", "1"}, {"item", "smooth_rough"}, {"value", 2}, {"code", b.code}});
  ASSERT_EQ(r->status, 200) << r->body;
  EXPECT_TRUE(storedAnswers(b.code).empty());
  // Off-scale, unknown, malformed: 400 with the reason, nothing stored.
  for (const json& bad : {json{{"form", "1"}, {"item", "tlx_effort"}, {"value", 42}},
                          json{{"form", "1"}, {"item", "smooth_rough"}, {"value", 9}},
                          json{{"form", "7"}, {"item", "smooth_rough"}, {"value", 2}},
                          json{{"form", "1"}, {"item", "nope"}, {"value", 2}},
                          json{{"form", "1"}, {"item", "tlx_effort"}, {"value", "40"}}}) {
    r = post(api, bad);
    EXPECT_EQ(r->status, 400) << bad.dump();
    EXPECT_TRUE(json::parse(r->body).contains("error"));
  }
  r = client_->Post(api.c_str(), "{not json", "application/json");
  EXPECT_EQ(r->status, 400);
  r = client_->Post(api.c_str(), std::string(10000, ' '), "application/json");
  EXPECT_EQ(r->status, 413);  // payload limit
  // The weights form opens after the last trial only.
  r = post(api, {{"form", "weights"}, {"item", "pair_effort__frustration"}, {"value", 4}});
  EXPECT_EQ(r->status, 409);
  const std::vector<Answer> stored = storedAnswers(a.code);
  ASSERT_EQ(stored.size(), 2u);
  EXPECT_EQ(stored[0].form, a.order[0]);  // slot 1 is stored as its condition
  const json state = get("/api/p/" + a.token + "/state");
  EXPECT_TRUE(state["forms"][0]["available"]);
  EXPECT_FALSE(state["forms"][1]["available"]);
  EXPECT_EQ(state["forms"][0]["answers"]["tlx_effort"], 40);
}

TEST_F(StudyServerTest, TrialsRunInThePlannedOrderAndStoreTheRobotsReportAndLog) {
  const Participant& a = plan_[0];
  auto r = post("/api/e/" + key_ + "/trial", {{"code", a.code}, {"slot", 1}});
  EXPECT_EQ(r->status, 409) << r->body;  // slot 2 before slot 1
  r = post("/api/e/" + key_ + "/trial", {{"code", "P-NOBODY"}, {"slot", 0}});
  EXPECT_EQ(r->status, 404);
  runTrial(a, 0);
  std::string error;
  auto db = StudyDb::open(path_, error);
  ASSERT_TRUE(db) << error;
  const std::vector<Trial> trials = db->trials(a.code, true);
  ASSERT_EQ(trials.size(), 1u);
  EXPECT_EQ(trials[0].condition, a.order[0]);
  EXPECT_EQ(trials[0].status, "done") << trials[0].output;
  EXPECT_EQ(trials[0].mode, "simulation");
  const json report = json::parse(trials[0].report_json);
  EXPECT_EQ(report["behaviour"], findCondition(a.order[0])->behaviour);
  EXPECT_EQ(report["collisions_while_moving"], 0);
  EXPECT_GT(trials[0].log_csv.size(), 100u);
  r = post("/api/e/" + key_ + "/trial", {{"code", a.code}, {"slot", 0}});
  EXPECT_EQ(r->status, 409) << r->body;  // done already
}

}  // namespace
}  // namespace hri::study
