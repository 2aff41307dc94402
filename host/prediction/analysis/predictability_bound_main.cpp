// hri-predictability-bound: how much of a hand's motion on recorded data can be forecast from its
// filtered past at all, beyond holding the filtered position (zero velocity)? Two estimators of
// that bound, each scored like `hri predict-eval` (ADE at the horizon against the raw future):
//  - linear: the best linear map from the 10 filtered past positions (and the filtered velocity
//    and the latest raw sample, all relative to the filtered position now) to the future
//    displacement, one map per step shared by the three axes, fitted for the mean Euclidean
//    error (iteratively reweighted least squares);
//  - kNN: the per-axis median future displacement of the k nearest past windows (nonlinear).
// Each is fitted on the training person and scored on the held-out one, and fitted on the
// held-out person itself (in-sample for linear, leave-one-recording-out for kNN): an optimistic
// bound no causal predictor trained elsewhere is expected to beat.
#include <CLI/CLI.hpp>
#include <Eigen/Dense>
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/guarded_main.hpp"
#include "cli/parse_flags.hpp"
#include "cli/range_validator.hpp"
#include "config/data_dir.hpp"
#include "prediction/observation_history.hpp"
#include "prediction/trajectory.hpp"

namespace {
using namespace hri::prediction;

constexpr int kPast = 10;  // filtered past positions at 0.1 s steps (the LSTM's window)
constexpr int kLinearF = kPast + 2;
constexpr double kGridS = 0.1;

struct Instant {
  Eigen::Matrix<double, 3, kLinearF> f;  // columns: past positions, velocity·0.1 s, raw latest
  Eigen::Matrix<double, 3, Eigen::Dynamic> y;  // future displacement per step
  int recording = 0;                           // Task/Human/trial, for leave-one-out
};

bool inList(const std::string& csv, const std::string& name) {
  size_t start = 0;
  while (start <= csv.size()) {
    const size_t end = std::min(csv.find(',', start), csv.size());
    if (csv.compare(start, end - start, name) == 0) return true;
    start = end + 1;
  }
  return false;
}

// persons: comma list. spacing_s: instants at least this far apart (90 Hz data).
std::vector<Instant> collect(const std::vector<HandTrajectory>& data, const std::string& persons,
                             int steps, double spacing_s) {
  std::vector<Instant> out;
  for (const HandTrajectory& tr : data) {
    if (!inList(persons, tr.person) || tr.t.empty()) continue;
    double last = -1e300;
    const std::string rec = tr.name.substr(0, tr.name.rfind('/'));
    const int rec_id = static_cast<int>(std::hash<std::string>{}(rec)&0x7fffffff);
    ObservationHistory h;
    h.reset();
    for (size_t n = 0; n < tr.t.size(); ++n) {
      const double t = tr.t[n];
      h.observe(t, tr.p[n], tr.valid[n] != 0);
      // The instants predict-eval scores: 1.2 s of history, the whole future known.
      if (t - tr.t.front() < 1.2 || t + steps * kGridS > tr.t.back() + 1e-9) continue;
      if (t - last < spacing_s) continue;
      LineFit now;
      if (!h.fit(h.lastValidTime(), 0.2, &now)) continue;
      Instant in;
      in.y.resize(3, steps);
      in.recording = rec_id;
      bool ok = true;
      for (int k = 0; k < steps && ok; ++k) {
        Eigen::Vector3d p;
        ok = interpolateRaw(tr, t + (k + 1) * kGridS, &p);
        in.y.col(k) = p - now.position;
      }
      for (int j = 1; j <= kPast && ok; ++j) {
        LineFit f;
        ok = h.fit(h.lastValidTime() - j * kGridS, 0.2, &f);
        in.f.col(j - 1) = f.position - now.position;
      }
      if (!ok) continue;
      last = t;
      in.f.col(kPast) = now.velocity * kGridS;
      in.f.col(kPast + 1) = (tr.valid[n] ? Eigen::Vector3d(tr.p[n]) : now.position) - now.position;
      out.push_back(in);
    }
  }
  return out;
}

// ADE over the steps of the displacement predictions pred(i) against the instants' futures.
template <class Predict>
double ade(const std::vector<Instant>& test, int steps, size_t stride, Predict pred) {
  double sum = 0.0;
  size_t n = 0;
  Eigen::Matrix<double, 3, Eigen::Dynamic> p(3, steps);
  for (size_t i = 0; i < test.size(); i += stride, ++n) {
    pred(i, &p);
    double cum = 0.0;
    for (int k = 0; k < steps; ++k) cum += (p.col(k) - test[i].y.col(k)).norm();
    sum += cum / steps;
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

using LinearMap = std::vector<Eigen::Matrix<double, kLinearF, 1>>;  // per step
LinearMap fitLinear(const std::vector<Instant>& train, int steps) {
  LinearMap w(static_cast<size_t>(steps), Eigen::Matrix<double, kLinearF, 1>::Zero());
  for (int k = 0; k < steps; ++k) {
    auto& wk = w[static_cast<size_t>(k)];
    for (int it = 0; it < 30; ++it) {  // IRLS for the mean Euclidean error, from zero velocity
      Eigen::Matrix<double, kLinearF, kLinearF> A = 1e-9 * decltype(A)::Identity();
      Eigen::Matrix<double, kLinearF, 1> b = decltype(b)::Zero();
      for (const Instant& in : train) {
        const Eigen::Vector3d r = in.f * wk - in.y.col(k);
        const double weight = 1.0 / std::max(r.norm(), 1e-3);
        A += weight * in.f.transpose() * in.f;
        b += weight * in.f.transpose() * in.y.col(k);
      }
      wk = A.ldlt().solve(b);
    }
  }
  return w;
}

void knnPredict(const std::vector<Instant>& train, const Instant& q, int k_nn, bool leave_out,
                int steps, std::vector<std::pair<double, size_t>>* d,
                Eigen::Matrix<double, 3, Eigen::Dynamic>* p) {
  d->resize(train.size());
  for (size_t j = 0; j < train.size(); ++j) {
    const bool same = leave_out && train[j].recording == q.recording;
    (*d)[j] = {same ? 1e300 : (train[j].f.leftCols<kPast>() - q.f.leftCols<kPast>()).squaredNorm(),
               j};
  }
  std::partial_sort(d->begin(), d->begin() + k_nn, d->end());
  std::vector<double> v(static_cast<size_t>(k_nn));
  for (int k = 0; k < steps; ++k) {
    for (int a = 0; a < 3; ++a) {
      for (int m = 0; m < k_nn; ++m) v[static_cast<size_t>(m)] = train[(*d)[m].second].y(a, k);
      std::nth_element(v.begin(), v.begin() + k_nn / 2, v.end());
      (*p)(a, k) = v[static_cast<size_t>(k_nn / 2)];
    }
  }
}
}  // namespace

static int runMain(int argc, char** argv) {
  CLI::App cli{"Predictability bound of recorded hand motion beyond zero velocity",
               "hri-predictability-bound"};
  std::string data = hri::config::dataPath(hri::config::kHumanAssemblyDir), train_person = "Human1",
              test_person = "Human2";
  double rate = 15.0, horizon = 0.5;
  int k_nn = 30;
  size_t stride = 4;
  std::string format = "auto";
  double spacing = 0.0;
  cli.add_option("--data", data,
                 "recordings: human-assembly folder, csv, or vr-pick-place file/folder");
  cli.add_option("--format", format, "auto, human-assembly, csv or vr-pick-place");
  cli.add_option("--spacing-s", spacing,
                 "instants at least this far apart (s; 0: every sample; 90 Hz VR data needs "
                 "e.g. 0.2 for the brute-force kNN)")
      ->check(hri::cli::inRange(0.0, 10.0));
  cli.add_option("--rate", rate, "assumed sampling rate (Hz)")
      ->check(hri::cli::inRange(1.0, 240.0));
  cli.add_option("--horizon-s", horizon, "horizon (multiple of 0.1 s)")
      ->check(hri::cli::inRange(0.1, 2.0));
  cli.add_option("--train-person", train_person, "person(s) to fit on (comma list)");
  cli.add_option("--test-person", test_person, "held-out person(s) to score (comma list)");
  cli.add_option("--knn", k_nn, "neighbours")->check(hri::cli::inRange(1, 500));
  cli.add_option("--knn-stride", stride, "score every Nth instant with kNN (brute force)")
      ->check(hri::cli::inRange(1, 100));
  if (auto code = hri::cli::parseOrExit(cli, argc, argv)) return *code;
  const int steps = static_cast<int>(horizon / kGridS + 0.5);
  const auto loaded = loadTrajectories(data, format, rate);
  if (!loaded.ok) {
    std::fprintf(stderr, "hri-predictability-bound: %s\n", loaded.error.c_str());
    return 2;
  }
  const auto train = collect(loaded.trajectories, train_person, steps, spacing);
  const auto test = collect(loaded.trajectories, test_person, steps, spacing);
  if (train.size() < static_cast<size_t>(k_nn) || test.size() < static_cast<size_t>(k_nn)) {
    std::fprintf(stderr, "hri-predictability-bound: too few instants (%zu %s, %zu %s)\n",
                 train.size(), train_person.c_str(), test.size(), test_person.c_str());
    return 2;
  }
  auto zero = [&](size_t, Eigen::Matrix<double, 3, Eigen::Dynamic>* p) { p->setZero(); };
  const double z_all = ade(test, steps, 1, zero), z_knn = ade(test, steps, stride, zero);
  std::printf(
      "ADE at %.1f s on %s (%zu instants; human-assembly at an assumed %.0f Hz), mm; "
      "gain = 1 - ADE/zero\n",
      horizon, test_person.c_str(), test.size(), rate);
  std::printf("%-44s %8s %8s %7s\n", "estimator", "ADE", "zero", "gain");
  auto row = [](const std::string& name, double a, double z) {
    std::printf("%-44s %8.2f %8.2f %6.1f%%\n", name.c_str(), 1e3 * a, 1e3 * z, 100 * (1 - a / z));
  };
  // Constant velocity from the same filter (the line fit's velocity), a classical reference.
  row("constant velocity (filtered, 0.2 s fit)",
      ade(test, steps, 1,
          [&](size_t i, Eigen::Matrix<double, 3, Eigen::Dynamic>* p) {
            for (int k = 0; k < steps; ++k) p->col(k) = (k + 1) * test[i].f.col(kPast);
          }),
      z_all);
  for (int pass = 0; pass < 2; ++pass) {
    const auto& fit_on = pass == 0 ? train : test;
    const LinearMap w = fitLinear(fit_on, steps);
    row("linear, fitted on " + (pass == 0 ? train_person : test_person + " (in-sample)"),
        ade(test, steps, 1,
            [&](size_t i, Eigen::Matrix<double, 3, Eigen::Dynamic>* p) {
              for (int k = 0; k < steps; ++k) p->col(k) = test[i].f * w[static_cast<size_t>(k)];
            }),
        z_all);
  }
  std::vector<std::pair<double, size_t>> d;
  for (int pass = 0; pass < 2; ++pass) {
    const auto& fit_on = pass == 0 ? train : test;
    row("kNN k=" + std::to_string(k_nn) + ", from " +
            (pass == 0 ? train_person : test_person + " (other recordings)"),
        ade(test, steps, stride,
            [&](size_t i, Eigen::Matrix<double, 3, Eigen::Dynamic>* p) {
              knnPredict(fit_on, test[i], k_nn, pass == 1, steps, &d, p);
            }),
        z_knn);
  }
  return 0;
}

int main(int argc, char** argv) {
  return hri::cli::guardedMain("hri-predictability-bound", [&] { return runMain(argc, argv); });
}
