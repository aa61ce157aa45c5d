#include "peer_directory.hpp"

namespace gazecast::server {

uint64_t RendezvousScore(const std::string& server_id, const std::string& device_id) {
  uint64_t h = 14695981039346656037ull;  // FNV-1a over "server\0device", then a final mix
  auto add = [&h](unsigned char c) { h = (h ^ c) * 1099511628211ull; };
  for (unsigned char c : server_id) add(c);
  add(0);
  for (unsigned char c : device_id) add(c);
  h ^= h >> 33, h *= 0xff51afd7ed558ccdull, h ^= h >> 33, h *= 0xc4ceb9fe1a85ec53ull, h ^= h >> 33;
  return h;
}

PeerDirectory::PeerDirectory(std::string self, double lease_s, double grace_s, double started_at)
    : self_(std::move(self)), lease_s_(lease_s), grace_s_(grace_s), started_at_(started_at) {}

void PeerDirectory::Heard(const std::string& server_id, double now) {
  std::lock_guard<std::mutex> lock(mutex_);
  last_heard_[server_id] = now;
}

std::vector<std::string> PeerDirectory::Live(double now) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> live;
  bool self_listed = false;
  for (const auto& [id, heard] : last_heard_)
    if (id == self_ || now - heard <= lease_s_) live.push_back(id), self_listed |= id == self_;
  if (!self_listed) live.push_back(self_);
  return live;
}

bool PeerDirectory::Owns(const std::string& device_id, double now) const {
  if (now - started_at_ < grace_s_) return false;
  std::string owner;
  uint64_t best = 0;
  for (const std::string& id : Live(now)) {
    const uint64_t score = RendezvousScore(id, device_id);
    if (owner.empty() || score > best || (score == best && id < owner)) owner = id, best = score;
  }
  return owner == self_;
}

}  // namespace gazecast::server
