#pragma once
// `hri study serve`: the study's web application (cpp-httplib). Two kinds of page:
//   /e/<experimenter key>   the experimenter's: participants, their schedule, start a trial
//   /p/<participant token>  one participant's questionnaires (NASA-TLX + semantic items)
// Each answer is one POST, committed to SQLite before the reply; a participant's page can reach
// only the data of the participant its token belongs to.
#include <memory>
#include <string>

#include "study/study_db.hpp"
#include "study/trial_runner.hpp"

namespace httplib {
class Server;
}

namespace hri::study {

struct ServeSettings {
  std::string bind = "127.0.0.1";
  int port = 8080;  // 0: any free port
  unsigned trial_seed = 0;
  TrialSettings trial;
};

class StudyServer {
 public:
  // Takes the open database; the experimenter key comes from its meta table.
  StudyServer(std::unique_ptr<StudyDb> db, ServeSettings settings);
  ~StudyServer();
  StudyServer(const StudyServer&) = delete;
  StudyServer& operator=(const StudyServer&) = delete;
  // Binds; returns the port (> 0) or -1 with error.
  int bind(std::string& error);
  void serve();  // blocks until stop()
  void stop();
  const std::string& experimenterKey() const { return key_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string key_;
};

}  // namespace hri::study
