#pragma once
// Builds a predictor by name ("lstm", "cv", "ca", "zero", "reach", "reach:<cap>", or
// "<primary>+<secondary>": CoveringPredictor) and applies the validated
// per-step uncertainty stored in the model file (when one is given).
#include <memory>
#include <string>

#include "prediction/hand_predictor.hpp"
#include "prediction/lstm_weights_file.hpp"

namespace hri::prediction {

// Path of the shipped weights inside the source tree.
inline constexpr const char* kShippedWeightsRelativePath =
    "host/prediction/weights/lstm_hand_predictor.txt";

// nullptr with *error for an unknown name or "lstm" without a model.
std::unique_ptr<HandPredictor> makePredictor(const std::string& name, const lstm::ModelFile* model,
                                             std::string* error);

}  // namespace hri::prediction
