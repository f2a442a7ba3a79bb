#include "hexswarm/run_record/recording_world_link.h"

namespace hexswarm::run_record {

void RecordingWorldLink::PublishTick(const Tick& tick) {
  link_->PublishTick(tick);
  std::lock_guard<std::mutex> lock(mu_);
  tap_->OnTick(tick);
}

void RecordingWorldLink::PublishObservation(const Observation& observation) {
  link_->PublishObservation(observation);
  std::lock_guard<std::mutex> lock(mu_);
  tap_->OnObservation(observation);
}

std::vector<MoveReport> RecordingWorldLink::Seen(std::vector<MoveReport> moves) {
  std::lock_guard<std::mutex> lock(mu_);
  for (const MoveReport& m : moves) tap_->OnMove(m);
  return moves;
}

std::vector<MoveReport> RecordingWorldLink::TakeMoves() { return Seen(link_->TakeMoves()); }

std::vector<MoveReport> RecordingWorldLink::WaitForMoves(std::chrono::milliseconds timeout) {
  return Seen(link_->WaitForMoves(timeout));
}

std::vector<Heartbeat> RecordingWorldLink::TakeHeartbeats() {
  std::vector<Heartbeat> beats = link_->TakeHeartbeats();
  std::lock_guard<std::mutex> lock(mu_);
  for (const Heartbeat& h : beats) tap_->OnHeartbeat(h);
  return beats;
}

}  // namespace hexswarm::run_record
