#include "firmware/core/plan_transfer_reporter.hpp"

#include <hri/protocol/executor_messages.hpp>

namespace hri::firmware {
namespace {

int lowestZero(std::uint64_t bits, int limit) {
  for (int i = 0; i < limit; ++i) {
    if (((bits >> i) & 1u) == 0) return i;
  }
  return limit;
}

}  // namespace

void PlanTransferReporter::init(const PlanTransferReporterConfig& config) {
  *this = PlanTransferReporter{};
  cfg_ = config;
}

void PlanTransferReporter::onPlanFrame(std::uint64_t now_us) {
  last_frame_us_ = now_us;
  frames_since_report_ = true;
}

bool PlanTransferReporter::process(const protocol::PlanReassembler::TransferView& v,
                                   std::uint64_t now_us, std::uint8_t counter,
                                   protocol::CanFrame& out) {
  if (!cfg_.enabled || !v.valid) return false;
  if (v.generation != generation_) {  // a new transmission: fresh allowance
    generation_ = v.generation;
    requests_ = 0;
    completions_ = 0;
  }
  protocol::PlanTransferReport r;
  r.base = v.base;
  r.header_seen = v.frames > 0;
  if (v.done) {
    // At once (the host stops resending), and again only if frames keep coming after it.
    if (completions_ >= cfg_.max_completions || (completions_ > 0 && !frames_since_report_) ||
        (completions_ > 0 && now_us < last_report_us_ + cfg_.repeat_us)) {
      return false;
    }
    r.complete = true;
    r.received = ~std::uint32_t{0};
    ++completions_;
    ++counters_.completions;
  } else {
    if (now_us < last_frame_us_ + cfg_.quiet_us || requests_ >= cfg_.max_requests) return false;
    // Due when the frames asked for last time have come (a new round) or the request is old.
    if (requests_ > 0 && !frames_since_report_ && now_us < last_report_us_ + cfg_.repeat_us) {
      return false;
    }
    const int limit = v.frames > 0 ? v.frames : static_cast<int>(protocol::kMaxPlanFrames);
    const int first = lowestZero(v.received, limit);
    if (first >= limit) return false;  // all announced frames here: completes on its own
    r.first = static_cast<std::uint8_t>(first);
    r.received = static_cast<std::uint32_t>(v.received >> first);
    ++requests_;
    ++counters_.requests;
  }
  frames_since_report_ = false;
  last_report_us_ = now_us;
  out = protocol::makePlanTransferReport(r, counter);
  return true;
}

}  // namespace hri::firmware
