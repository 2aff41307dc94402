#pragma once
// The analysed measures, one row per participant x condition x measure (long format):
// tlx_global, tlx_weighted (needs the participant's 15 pairwise comparisons) and the ten
// semantic-differential items. Incomplete questionnaires give no row for what they lack.
#include <string>
#include <vector>

#include "study/study_db.hpp"

namespace hri::study {

struct MeasureRow {
  std::string participant, condition, measure;
  double value = 0;
};

std::vector<std::string> measureNames();
std::vector<MeasureRow> measureRows(const std::vector<Participant>& participants,
                                    const std::vector<Answer>& answers);
// CSV "participant,condition,measure,value" (with a leading "study," column if study >= 0).
std::string measureCsvHeader(bool with_study);
std::string measureCsvLines(const std::vector<MeasureRow>& rows, int study = -1);

// Per participant and form: the items still unanswered (the experimenter page shows them).
std::vector<std::string> missingItems(const std::vector<Answer>& answers, const std::string& code,
                                      const std::string& form);

}  // namespace hri::study
