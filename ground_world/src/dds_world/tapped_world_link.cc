#include "hexswarm/dds_world/tapped_world_link.h"

namespace hexswarm {

void TappedWorldLink::PublishTick(const Tick& tick) {
  link_->PublishTick(tick);
  std::lock_guard<std::mutex> lock(mu_);
  tap_->OnTick(tick);
}

void TappedWorldLink::PublishObservation(const Observation& observation) {
  link_->PublishObservation(observation);
  std::lock_guard<std::mutex> lock(mu_);
  tap_->OnObservation(observation);
}

std::vector<MoveReport> TappedWorldLink::Seen(std::vector<MoveReport> moves) {
  std::lock_guard<std::mutex> lock(mu_);
  for (const MoveReport& m : moves) tap_->OnMove(m);
  return moves;
}

std::vector<MoveReport> TappedWorldLink::TakeMoves() { return Seen(link_->TakeMoves()); }

std::vector<MoveReport> TappedWorldLink::WaitForMoves(std::chrono::milliseconds timeout) {
  return Seen(link_->WaitForMoves(timeout));
}

std::vector<Heartbeat> TappedWorldLink::TakeHeartbeats() {
  std::vector<Heartbeat> beats = link_->TakeHeartbeats();
  std::lock_guard<std::mutex> lock(mu_);
  for (const Heartbeat& h : beats) tap_->OnHeartbeat(h);
  return beats;
}

}  // namespace hexswarm
