#pragma once
// The LSTM predictor's weights file (format documented in docs/prediction.md): a text file that
// starts with "hri-lstm-predictor <version>", then "meta <key> <value...>" lines (training data,
// split, seed, normalisation, command) and "tensor <name> <rows> <cols>" blocks with one row of
// values per line, then "end". Host-side code (loading allocates; inference does not).
#include <map>
#include <string>
#include <vector>

#include "prediction/hand_predictor.hpp"
#include "prediction/lstm_network.hpp"

namespace hri::prediction::lstm {

inline constexpr int kWeightsFormatVersion = 1;
// Validation limits of "tensor uncertainty.<name> 1 N" (docs/prediction.md): N is checked before
// any value is read, every radius must lie in [0, kMaxUncertaintyRadiusM] (NaN cannot pass).
inline constexpr int kMaxUncertaintySteps = kMaxPredictionSteps;
inline constexpr double kMaxUncertaintyRadiusM = 10.0;

struct ModelFile {
  NetworkWeights weights;
  double scale_m = 0.01;  // normalisation: metres per unit of network input/output
  // Validated per-step p95 error (m) by predictor name ("lstm", "cv", "ca", "zero"); may be empty.
  std::map<std::string, std::vector<double>> uncertainty_p95;
  std::map<std::string, std::string> meta;  // training metadata, free-form values
};

struct LoadResult {
  bool ok = false;
  std::string error;  // names the file, line, tensor and shape that were wrong
};

LoadResult loadModelFile(const std::string& path, ModelFile* out);
// Writes with full precision; returns false with *error on I/O failure.
bool saveModelFile(const std::string& path, const ModelFile& model, std::string* error);

}  // namespace hri::prediction::lstm
