#pragma once
// `hri study plan`: anonymous participant codes and a counterbalanced condition order.
#include <string>
#include <vector>

#include "study/study_db.hpp"

namespace hri::study {

inline constexpr int kMaxParticipants = 10000;

// Codes and orders are reproducible from the seed; tokens are fresh random (never from the seed:
// whoever knows the seed must not be able to open a participant's page). Participants are dealt
// to the Latin-square rows in blocks of four, each block in a seeded random row order, so every
// complete block of four is exactly counterbalanced.
std::vector<Participant> makePlan(int participants, unsigned seed);

// 128 random bits from /dev/urandom as 32 hex digits; empty if /dev/urandom cannot be read.
std::string randomToken();

}  // namespace hri::study
