#include "study/study_server.hpp"

#include <httplib.h>

#include <mutex>
#include <nlohmann/json.hpp>

#include "study/study_design.hpp"
#include "study/study_measures.hpp"
#include "study/study_pages.hpp"

namespace hri::study {
namespace {

using nlohmann::json;

void reply(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(body.dump(), "application/json");
}

void fail(httplib::Response& res, int status, const std::string& message) {
  reply(res, status, json{{"error", message}});
}

// The questionnaire as the participant page renders it (one source: study_design.hpp).
json questionsJson() {
  json tlx = json::array(), semantic = json::array(), pairs = json::array();
  for (int s = 0; s < 6; ++s) tlx.push_back({{"item", tlxRatingItem(s)}, {"label", kTlxLabels[s]}});
  for (const SemanticItem& s : kSemanticItems) {
    semantic.push_back({{"item", s.item}, {"left", s.left}, {"right", s.right}});
  }
  for (const TlxPair& p : tlxPairs()) {
    pairs.push_back({{"item", tlxPairItem(p)},
                     {"a", {{"value", p.a}, {"label", kTlxLabels[p.a]}}},
                     {"b", {{"value", p.b}, {"label", kTlxLabels[p.b]}}}});
  }
  return {{"tlx", tlx}, {"semantic", semantic}, {"pairs", pairs}, {"points", kSemanticPoints}};
}

bool trialDone(const std::vector<Trial>& trials, const std::string& condition) {
  for (const Trial& t : trials) {
    if (t.condition == condition && t.status == "done") return true;
  }
  return false;
}

// Participant-facing form name ("1".."4" = presentation slot, "weights") -> database form (the
// condition code, or weights). The participant never sees condition codes (blind to condition).
std::optional<std::string> dbForm(const Participant& p, const std::string& form) {
  if (form == kWeightsForm) return std::string(kWeightsForm);
  for (int slot = 0; slot < 4; ++slot) {
    if (form == std::to_string(slot + 1)) return p.order[slot];
  }
  return std::nullopt;
}

bool formAvailable(const Participant& p, const std::vector<Trial>& trials,
                   const std::string& db_form) {
  if (db_form != kWeightsForm) return trialDone(trials, db_form);
  for (const std::string& c : p.order) {
    if (!trialDone(trials, c)) return false;
  }
  return true;
}

}  // namespace

struct StudyServer::Impl {
  ServeSettings settings;
  std::mutex db_mutex;  // one connection, used by the request threads and the trial thread
  std::unique_ptr<StudyDb> db;
  TrialRunner runner;
  httplib::Server http;

  Impl(std::unique_ptr<StudyDb> d, ServeSettings s)
      : settings(std::move(s)), db(std::move(d)), runner(settings.trial) {}

  json participantState(const Participant& p) {
    const std::vector<Trial> trials = db->trials(p.code);
    const std::vector<Answer> answers = db->answers(p.code);
    json forms = json::array();
    auto add = [&](const std::string& name, const std::string& title, const std::string& f) {
      json given = json::object();
      for (const Answer& a : answers) {
        if (a.form == f) given[a.item] = a.value;
      }
      forms.push_back({{"form", name},
                       {"title", title},
                       {"available", formAvailable(p, trials, f)},
                       {"answers", given},
                       {"missing", missingItems(answers, p.code, f)}});
    };
    for (int slot = 0; slot < 4; ++slot) {
      add(std::to_string(slot + 1), "Trial " + std::to_string(slot + 1), p.order[slot]);
    }
    add(kWeightsForm, "Workload weights", kWeightsForm);
    return {{"code", p.code}, {"forms", forms}};
  }

  json experimenterState() {
    json ps = json::array();
    json running = nullptr;
    for (const Participant& p : db->participants()) {
      const std::vector<Trial> trials = db->trials(p.code);
      const std::vector<Answer> answers = db->answers(p.code);
      json tj = json::object(), missing = json::object();
      for (const Trial& t : trials) {
        tj[t.condition] = {{"status", t.status}, {"exit_code", t.exit_code}};
        if (t.status == "running") running = {{"code", p.code}, {"condition", t.condition}};
      }
      for (const std::string& f :
           {p.order[0], p.order[1], p.order[2], p.order[3], std::string(kWeightsForm)}) {
        missing[f] = missingItems(answers, p.code, f).size();
      }
      json order = json::array();
      for (const std::string& c : p.order) {
        const Condition* cond = findCondition(c);
        order.push_back({{"condition", c}, {"behaviour", cond->behaviour}, {"label", cond->label}});
      }
      ps.push_back({{"code", p.code},
                    {"url", "/p/" + p.token},
                    {"order", order},
                    {"trials", tj},
                    {"missing", missing}});
    }
    return {{"mode", runner.mode()},
            {"scenario", settings.trial.scenario},
            {"duration_s", settings.trial.duration_s},
            {"running", running},
            {"participants", ps}};
  }

  void routes(const std::string& key) {
    http.set_payload_max_length(4096);  // an answer is ~60 bytes
    http.Get("/", [](const httplib::Request&, httplib::Response& res) {
      res.set_content("hri study server: open the link you were given.\n", "text/plain");
    });
    http.Get(R"(/e/([0-9a-f]{32}))", [key](const httplib::Request& req, httplib::Response& res) {
      if (req.matches[1] != key) return fail(res, 404, "no such page");
      res.set_header("Cache-Control", "no-store");
      res.set_content(kExperimenterPage, "text/html; charset=utf-8");
    });
    http.Get(R"(/api/e/([0-9a-f]{32})/state)",
             [this, key](const httplib::Request& req, httplib::Response& res) {
               if (req.matches[1] != key) return fail(res, 404, "no such page");
               std::lock_guard<std::mutex> lock(db_mutex);
               reply(res, 200, experimenterState());
             });
    http.Post(R"(/api/e/([0-9a-f]{32})/trial)",
              [this, key](const httplib::Request& req, httplib::Response& res) {
                if (req.matches[1] != key) return fail(res, 404, "no such page");
                startTrial(req, res);
              });
    http.Get(R"(/p/([0-9a-f]{32}))", [this](const httplib::Request& req, httplib::Response& res) {
      std::lock_guard<std::mutex> lock(db_mutex);
      if (!db->participantByToken(req.matches[1])) return fail(res, 404, "no such page");
      res.set_header("Cache-Control", "no-store");
      res.set_content(kParticipantPage, "text/html; charset=utf-8");
    });
    http.Get(R"(/api/p/([0-9a-f]{32})/state)",
             [this](const httplib::Request& req, httplib::Response& res) {
               std::lock_guard<std::mutex> lock(db_mutex);
               const std::optional<Participant> p = db->participantByToken(req.matches[1]);
               if (!p) return fail(res, 404, "no such page");
               json state = participantState(*p);
               state["questions"] = questionsJson();
               reply(res, 200, state);
             });
    http.Post(R"(/api/p/([0-9a-f]{32})/answer)",
              [this](const httplib::Request& req, httplib::Response& res) { answer(req, res); });
  }

  void answer(const httplib::Request& req, httplib::Response& res) {
    json body;
    try {
      body = json::parse(req.body);
    } catch (const json::exception&) {
      return fail(res, 400, "body must be JSON {form, item, value}");
    }
    if (!body.is_object() || !body.contains("form") || !body["form"].is_string() ||
        !body.contains("item") || !body["item"].is_string() || !body.contains("value") ||
        !body["value"].is_number()) {
      return fail(res, 400, "body must be JSON {form: string, item: string, value: number}");
    }
    const std::string form = body["form"], item = body["item"];
    const double value = body["value"];
    std::lock_guard<std::mutex> lock(db_mutex);
    // The token alone decides whose data this is: nothing in the body names a participant.
    const std::optional<Participant> p = db->participantByToken(req.matches[1]);
    if (!p) return fail(res, 404, "no such page");
    const std::optional<std::string> f = dbForm(*p, form);
    if (!f) return fail(res, 400, "unknown form '" + form + "'");
    if (const auto bad = checkAnswer(*f, item, value)) return fail(res, 400, *bad);
    if (!formAvailable(*p, db->trials(p->code), *f)) {
      return fail(res, 409, "form '" + form + "' opens after its trial");
    }
    std::string error;
    if (!db->setAnswer(p->code, *f, item, value, error)) {
      return fail(res, 503, "not saved: " + error);
    }
    reply(res, 200,
          {{"saved", true}, {"missing", missingItems(db->answers(p->code), p->code, *f)}});
  }

  void startTrial(const httplib::Request& req, httplib::Response& res) {
    json body;
    try {
      body = json::parse(req.body);
    } catch (const json::exception&) {
      return fail(res, 400, "body must be JSON {code, slot}");
    }
    if (!body.is_object() || !body.contains("code") || !body["code"].is_string() ||
        !body.contains("slot") || !body["slot"].is_number_integer()) {
      return fail(res, 400, "body must be JSON {code: string, slot: 0..3}");
    }
    const int slot = body["slot"];
    std::lock_guard<std::mutex> lock(db_mutex);
    const std::optional<Participant> p = db->participantByCode(body["code"]);
    if (!p) return fail(res, 404, "unknown participant");
    if (slot < 0 || slot > 3) return fail(res, 400, "slot must be 0..3");
    const std::vector<Trial> trials = db->trials(p->code);
    // The schedule is the counterbalancing: trials run in the planned order only.
    for (int s = 0; s < slot; ++s) {
      if (!trialDone(trials, p->order[s])) {
        return fail(res, 409, "trial " + std::to_string(s + 1) + " is not done yet");
      }
    }
    const std::string condition = p->order[slot];
    std::string error;
    if (!db->startTrial(p->code, condition, runner.mode(), error)) return fail(res, 409, error);
    auto done = [this](const Trial& t) {
      std::lock_guard<std::mutex> l(db_mutex);
      std::string e;
      if (!db->finishTrial(t, e))
        std::fprintf(stderr, "hri study serve: trial not stored: %s\n", e.c_str());
    };
    if (!runner.start(p->code, condition, settings.trial_seed, done, error)) {
      Trial t{p->code, condition, "failed", runner.mode(), -1, "", "", "", "", error};
      std::string e;
      db->finishTrial(t, e);
      return fail(res, 500, error);
    }
    reply(res, 202, {{"started", {{"code", p->code}, {"slot", slot}, {"condition", condition}}}});
  }
};

StudyServer::StudyServer(std::unique_ptr<StudyDb> db, ServeSettings settings) {
  key_ = db->meta("experimenter_key").value_or("");
  db->failStaleTrials();
  impl_ = std::make_unique<Impl>(std::move(db), std::move(settings));
  impl_->routes(key_);
}

StudyServer::~StudyServer() = default;

int StudyServer::bind(std::string& error) {
  if (key_.size() != 32) {
    error = "the database has no experimenter key (was it made by hri study plan?)";
    return -1;
  }
  const std::string& host = impl_->settings.bind;
  int port = impl_->settings.port;
  if (port == 0) {
    port = impl_->http.bind_to_any_port(host);
  } else if (!impl_->http.bind_to_port(host, port)) {
    port = -1;
  }
  if (port <= 0) {
    error = "cannot listen on " + host + ":" + std::to_string(impl_->settings.port);
    return -1;
  }
  return port;
}

void StudyServer::serve() {
  impl_->http.listen_after_bind();
}
void StudyServer::stop() {
  impl_->http.stop();
}

}  // namespace hri::study
