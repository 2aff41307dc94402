#pragma once
// `hri study simulate`: synthetic participants answering with known effects. Each measure follows
//   y = intercept + velocity*v + distance*d + interaction*v*d + u_participant + e,
// with v = +-0.5 (acceleration +0.5), d = +-0.5 (far +0.5): the coding the analysis uses, so its
// fixed effects are the main effects and the difference of differences (docs/study.md).
// u ~ N(0, participant_sd^2), e ~ N(0, residual_sd^2).
#include <map>
#include <string>
#include <vector>

#include "study/study_db.hpp"

namespace hri::study {

struct MeasureEffects {
  double intercept = 0, velocity = 0, distance = 0, interaction = 0;
  double participant_sd = 0, residual_sd = 0;
};

struct Effects {
  std::map<std::string, MeasureEffects> measures;  // tlx_global, tlx_weighted, semantic items
  // Round answers to the form's scale (0..100 by 5, 1..4) as real participants answer; biases
  // the known effects (clipping at the scale's ends), so recovery checks use false.
  bool round = false;
};

// Parses an effects JSON file (docs/study.md): per measure either the fixed effects or the four
// condition means ("means": {"DN":..,"DF":..,"AN":..,"AF":..}), and either participant_sd +
// residual_sd or the total "sd" with the intra-class correlation "icc". False + error naming the
// file and key if anything is missing, unknown, non-finite or out of range.
bool loadEffects(const std::string& path, Effects& out, std::string& error);

// All answers of all participants for all four conditions and the weights form.
std::vector<Answer> simulateAnswers(const std::vector<Participant>& participants,
                                    const Effects& effects, unsigned seed);

}  // namespace hri::study
