#pragma once
// The study's SQLite database: participants (anonymous code + unguessable page token), their
// condition order, trials (status, the robot's report and log) and answers. Every write is one
// transaction, committed before the call returns (WAL journal, synchronous=FULL).
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace hri::study {

struct Participant {
  std::string code;   // anonymous, shown to the experimenter
  std::string token;  // the participant page's URL secret
  int latin_row = 0;
  std::array<std::string, 4> order;  // condition codes in presentation order
};

struct Answer {
  std::string code, form, item;
  double value = 0;
  std::string answered_at;
};

struct Trial {
  std::string code, condition, status;  // status: running | done | failed
  std::string mode;                     // simulation | can:<bus> | synthetic
  int exit_code = -1;
  std::string started_at, finished_at;
  std::string report_json, log_csv, output;
};

class StudyDb {
 public:
  // Opens (creating the schema if new). nullopt + error if the file cannot be opened or is not
  // a study database of this version.
  static std::unique_ptr<StudyDb> open(const std::string& path, std::string& error);
  ~StudyDb();
  StudyDb(const StudyDb&) = delete;
  StudyDb& operator=(const StudyDb&) = delete;

  std::optional<std::string> meta(const std::string& key);
  bool setMeta(const std::string& key, const std::string& value, std::string& error);

  // All participants added in one transaction; fails (nothing written) if any code exists.
  bool addParticipants(const std::vector<Participant>& ps, std::string& error);
  std::vector<Participant> participants();
  std::optional<Participant> participantByToken(const std::string& token);
  std::optional<Participant> participantByCode(const std::string& code);

  // Insert or replace one answer; committed when this returns true.
  bool setAnswer(const std::string& code, const std::string& form, const std::string& item,
                 double value, std::string& error);
  // Many answers in one transaction (synthetic studies).
  bool setAnswers(const std::vector<Answer>& answers, std::string& error);
  std::vector<Answer> answers(const std::string& code);
  std::vector<Answer> allAnswers();

  // A trial starts only if no trial is running and this one is not done yet.
  bool startTrial(const std::string& code, const std::string& condition, const std::string& mode,
                  std::string& error);
  bool finishTrial(const Trial& t, std::string& error);
  std::vector<Trial> trials(const std::string& code, bool with_payload = false);
  // Marks trials left "running" by a server that died as failed (on start of a new server).
  int failStaleTrials();

 private:
  explicit StudyDb(sqlite3* db) : db_(db) {}
  bool exec(const char* sql, std::string& error);
  sqlite3* db_;
};

std::string utcNow();  // ISO 8601, seconds

}  // namespace hri::study
