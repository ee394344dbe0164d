#include "soc/envs/infant_protocol.hpp"

#include <stdexcept>

namespace soc {

void validate(const ProtocolParams& p) {
  if (p.distances.empty()) throw std::invalid_argument("distances must not be empty");
  if (p.close.empty()) throw std::invalid_argument("close must not be empty");
  for (double d : p.distances) {
    if (!(d > 0.0)) throw std::invalid_argument("distances must be > 0");
  }
  for (double d : p.close) {
    if (!(d > 0.0)) throw std::invalid_argument("close distances must be > 0");
  }
  if (p.sequences < 1) throw std::invalid_argument("sequences must be >= 1");
}

std::vector<double> protocol_sequence(const ProtocolParams& p, Rng& rng) {
  auto close_pair = [&] {
    std::vector<double> c = p.close;
    shuffle(c, rng);
    return std::vector<double>{c[0], c[1 % c.size()]};
  };
  std::vector<double> seq = close_pair();
  std::vector<double> middle = p.distances;
  shuffle(middle, rng);
  seq.insert(seq.end(), middle.begin(), middle.end());
  const std::vector<double> end = close_pair();
  seq.insert(seq.end(), end.begin(), end.end());
  return seq;
}

std::vector<std::vector<double>> protocol_session(const ProtocolParams& p, Rng& rng) {
  validate(p);
  std::vector<std::vector<double>> session;
  for (int s = 0; s < p.sequences; ++s) session.push_back(protocol_sequence(p, rng));
  return session;
}

}  // namespace soc
