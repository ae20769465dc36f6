#pragma once
// Zero-lag low-pass, as in the documented characteristic-value method
// (docs/human-grf.md: "4th-order zero-lag Butterworth, 20 Hz").
#include <vector>

namespace hallux::grf {

// A 2nd-order Butterworth run forward and backward: zero phase, 4th-order
// magnitude roll-off (-6 dB at cutoff_hz).  The ends are padded with an odd
// reflection so a stance that starts near the file edge is not pulled to 0.
// Returns x unchanged if cutoff_hz <= 0 or >= the Nyquist rate.
std::vector<double> lowpass_zero_lag(const std::vector<double>& x, double sample_hz, double cutoff_hz);

}  // namespace hallux::grf
