#pragma once
// ExecutorNode: the whole firmware application, portable. Host bus: plan frames in (reassembled,
// then validated by the executor), status / EMCY / heartbeat out, fault-reset command in. Arm bus:
// the DriveManager. Ports call onHostFrame/onArmFrame for every received frame and step() once
// per control period, then send what the queues hold. Time passed in; no heap.
#include <cstdint>

#include <hri/protocol/executor_messages.hpp>
#include <hri/protocol/frame_queue.hpp>
#include <hri/protocol/plan_codec.hpp>

#include "firmware/core/drive_manager.hpp"
#include "firmware/core/emcy_producer.hpp"
#include "firmware/core/joint_velocity_executor.hpp"
#include "firmware/core/plan_transfer_reporter.hpp"

namespace hri::firmware {

using HostTxQueue = protocol::FrameQueue<8>;

struct ExecutorNodeConfig {
  ExecutorConfig executor{};
  DriveManagerConfig drives{};
  std::uint32_t bus_cycle_divider = 1;     // drive PDOs + SYNC every Nth control step
  std::uint32_t status_period_us = 10000;  // status frame to the host
  std::uint32_t heartbeat_period_us = 100000;
  EmcyProducerConfig emcy{};              // inhibit time (0x1015)
  PlanTransferReporterConfig transfer{};  // repeat requests for lost plan frames
};

struct ExecutorNodeCounters {
  std::uint32_t host_frames = 0;
  std::uint32_t plans_received = 0;  // complete and intact
  std::uint32_t plans_rejected = 0;  // by the executor's validation
  std::uint32_t plans_late = 0;      // complete only after their start time (then re-checked)
  std::uint32_t emcy_sent = 0;
  std::uint32_t tx_overflows = 0;
};

class ExecutorNode {
 public:
  bool init(const ExecutorNodeConfig& config, std::uint64_t now_us);
  void onHostFrame(const protocol::CanFrame& f, std::uint64_t now_us);
  void onArmFrame(const protocol::CanFrame& f, std::uint64_t now_us);
  void step(std::uint64_t now_us, ArmTxQueue& arm_tx, HostTxQueue& host_tx);

  const JointVelocityExecutor& executor() const { return executor_; }
  const DriveManager& drives() const { return drives_; }
  const protocol::PlanReassembler& reassembler() const { return reassembler_; }
  const ExecutorOutput& lastOutput() const { return out_; }
  const ExecutorNodeCounters& counters() const { return counters_; }
  const EmcyProducer& emcy() const { return emcy_; }
  const PlanTransferReporter& transferReporter() const { return transfer_; }
  PlanVerdict lastVerdict() const { return last_verdict_; }

 private:
  void raiseEmcy(std::uint16_t code, std::uint8_t flags, std::uint8_t detail);
  void push(const protocol::CanFrame& f, HostTxQueue& tx);

  ExecutorNodeConfig cfg_{};
  JointVelocityExecutor executor_{};
  DriveManager drives_{};
  protocol::PlanReassembler reassembler_{};
  EmcyProducer emcy_{};
  PlanTransferReporter transfer_{};
  ExecutorOutput out_{};
  ExecutorNodeCounters counters_{};
  PlanVerdict last_verdict_ = PlanVerdict::kAccepted;
  std::uint32_t step_count_ = 0;
  std::uint64_t next_status_us_ = 0;
  std::uint64_t next_heartbeat_us_ = 0;
  std::uint8_t status_counter_ = 0;
  std::uint8_t report_counter_ = 0;
  std::uint8_t reported_flags_ = 0;
  std::uint8_t latched_faults_ = 0;  // drive / heartbeat / plan loss, as of the last step
  bool booted_ = false;              // boot-up message sent
  bool reset_requested_ = false;
};

}  // namespace hri::firmware
