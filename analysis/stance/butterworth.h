// Butterworth low-pass design with scipy.signal.butter semantics. The foot trajectories are
// smoothed with "order 3, 5 Hz" as scipy defines it (no zero-lag cut-off correction), so the
// coefficients must be scipy's: the same analog prototype, tan pre-warp, lp2lp and bilinear
// transform, and polynomial expansion, each in numpy's operation order. The coefficients are
// bit-identical to scipy's except where numpy's vectorised tan differs from the C library's in
// the last bit (then within 1e-15 relative); see butterworth_test.cpp.
#pragma once

#include <vector>

#include "analysis/io/read_error.h"

namespace holostep::stance {

// Transfer function b(z)/a(z), coefficients of z^0, z^-1, ...; a[0] == 1.
struct TransferFunction {
  std::vector<double> b;
  std::vector<double> a;
};

// scipy.signal.butter(order, wn) (low-pass, output='ba') for wn in (0, 1), wn = 1 at Nyquist.
io::Result<TransferFunction> butterworth_normalized(int order, double wn);

// scipy.signal.butter(order, cutoff_hz / (rate_hz / 2)): errors unless 0 < cutoff < rate / 2 and
// order >= 1.
io::Result<TransferFunction> butterworth(int order, double cutoff_hz, double rate_hz);

}  // namespace holostep::stance
