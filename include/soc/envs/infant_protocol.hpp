#pragma once
// The infant reaching study's protocol (paper, "Observation data"; Grzyb, del Pobil
// & Smith): a ball on a dowel appears at 30, 37, 47, 60 or 70 cm. A sequence of 9
// trials opens and closes with two trials at close distances, to keep the infant
// motivated, with the five distances in a pseudo-random order in the middle:
//
//     close close | d1 d2 d3 d4 d5 | close close      (d1..d5 a permutation)
//
// The sequence is repeated up to three times; no reward is given. The "time" a
// distance is presented (Fig. 2) is the number of the sequence.
//
//   parameter  | default            | valid
//   -----------+--------------------+-------------------------------------
//   distances  | 30, 37, 47, 60, 70 | at least one, > 0
//   close      | 30, 37             | at least one, > 0
//   sequences  | 3                  | >= 1
#include <vector>

#include "soc/core/random.hpp"

namespace soc {

struct ProtocolParams {
  std::vector<double> distances = {30, 37, 47, 60, 70};
  std::vector<double> close = {30, 37};
  int sequences = 3;
};

/// Throws std::invalid_argument naming the bad parameter.
void validate(const ProtocolParams& params);

/// One sequence: two close trials (the close distances in a random order, cycling
/// if there are fewer than two), the distances in a random order, two close trials.
std::vector<double> protocol_sequence(const ProtocolParams& params, Rng& rng);

/// `sequences` sequences, each drawn independently.
std::vector<std::vector<double>> protocol_session(const ProtocolParams& params, Rng& rng);

/// Fisher-Yates shuffle with soc's stream (std::shuffle's use of the generator is
/// implementation-defined).
template <class T>
void shuffle(std::vector<T>& v, Rng& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.below(i)]);
}

}  // namespace soc
