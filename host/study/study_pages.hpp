#pragma once
// The two HTML pages (self-contained: inline CSS and JS, no external resources).
namespace hri::study {
extern const char* const kExperimenterPage;
extern const char* const kParticipantPage;
}  // namespace hri::study
