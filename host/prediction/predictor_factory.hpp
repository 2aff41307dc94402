#pragma once
// Builds a predictor by name (below; "<primary>+<secondary>": CoveringPredictor) and applies the
// validated per-step uncertainty stored in the model file (when one is given).
#include <memory>
#include <string>

#include "prediction/hand_predictor.hpp"
#include "prediction/lstm_weights_file.hpp"
#include "prediction/measurement_noise.hpp"

namespace hri::prediction {

// Path of the shipped weights inside the source tree.
inline constexpr const char* kShippedWeightsRelativePath =
    "host/prediction/weights/lstm_hand_predictor.txt";

// What the factory knows about the sensor. Default (sigma 0): nothing, the parameters tuned on
// human-assembly at 15 Hz, which the closed loop's figures were measured with.
struct PredictorOptions {
  SourceNoise noise;  // estimateMeasurementNoise(recordings) or set per source
};

// Fit half-width scale for a source, relative to the human-assembly tuning (1 there, smaller for
// cleaner or faster data): the error-minimising window of a line fit grows as
// (sigma^2 * step)^(1/5) (noise of the slope ~ sigma^2 / (N T^2), bias ~ T).
double fitWindowScale(const SourceNoise& noise);
// The per-axis noise human-assembly (15 Hz assumed) gives estimateMeasurementNoise (m, s).
inline constexpr double kReferenceSigmaM = 0.00163;
inline constexpr double kReferenceStepS = 1.0 / 15.0;

// Experts of "select" without a list (ExpertSelectionPredictor).
inline constexpr const char* kDefaultSelectionExperts = "zero/kcv/imm/lstm";

// Experts of "gate" without a pair (MotionGatedPredictor): rest expert / moving expert.
inline constexpr const char* kDefaultGateExperts = "zero/kcv";

// Names: zero, cv, ca, kcv (Kalman constant velocity), imm (stationary + cv + ca), lstm, reach,
// reach:<cap m>, select[:E1/E2...][:tau=S][:beta=B] (online expert selection),
// gate[:REST/MOVING][:k=K][:v=V][:w=S][:off=R][:hold=S] (stationary/moving detector),
// <primary>+<secondary> (enclosing-sphere cover), <primary>^<secondary> (cover centred on the
// primary's forecast). nullptr with *error for an unknown name or "lstm" without
// a model.
std::unique_ptr<HandPredictor> makePredictor(const std::string& name, const lstm::ModelFile* model,
                                             std::string* error,
                                             const PredictorOptions& options = {});

}  // namespace hri::prediction
