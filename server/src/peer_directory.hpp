// The prediction servers sharing a domain and which one forecasts a device. Every server hears every
// server's status (its own included) and counts a server live while its status keeps arriving within the
// lease; the owner of a device is the live server with the highest rendezvous score for it, which every
// server computes alike from the same set, so each device has one owner and, when a server goes, only its
// devices move. A server owns nothing for its first `grace_s` (it must hear its peers first; their statuses
// are transient local, so a new server hears each one's latest as soon as it matches).
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace gazecast::server {

// A fixed 64-bit hash of (server, device): the same on every machine and build.
uint64_t RendezvousScore(const std::string& server_id, const std::string& device_id);

class PeerDirectory {
 public:
  PeerDirectory(std::string self, double lease_s, double grace_s, double started_at);

  void Heard(const std::string& server_id, double now);
  bool Owns(const std::string& device_id, double now) const;
  std::vector<std::string> Live(double now) const;  // in name order, self included

 private:
  std::string self_;
  double lease_s_, grace_s_, started_at_;
  mutable std::mutex mutex_;
  std::map<std::string, double> last_heard_;
};

}  // namespace gazecast::server
