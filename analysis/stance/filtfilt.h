// Zero-phase filtering with scipy.signal.filtfilt's defaults (method='pad', padtype='odd',
// padlen = 3·max(len(a), len(b))): odd reflection of padlen samples at each end, a forward and a
// backward Direct-Form-II-transposed pass, each started from the filter's step-response steady
// state (lfilter_zi) scaled by the first sample it sees. Every operation is done in scipy's
// order (the project builds with -ffp-contract=off), so with scipy's b, a the output is
// bit-identical to scipy's; edges matter because stances are often at the ends of a trial.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "analysis/io/read_error.h"
#include "analysis/stance/butterworth.h"

namespace holostep::stance {

// scipy.signal.lfilter_zi(b, a): the state of lfilter for which a unit step input gives a unit
// step response from the first sample. Length max(len(a), len(b)) - 1.
io::Result<std::vector<double>> lfilter_zi(std::span<const double> b, std::span<const double> a);

// scipy.signal.lfilter(b, a, x, zi=zi)[0]: zi must have max(len(a), len(b)) - 1 entries.
io::Result<std::vector<double>> lfilter(std::span<const double> b, std::span<const double> a,
                                        std::span<const double> x, std::span<const double> zi);

// The padding filtfilt adds at each end: 3·max(len(a), len(b)). The signal needs more samples.
std::size_t filtfilt_padlen(std::span<const double> b, std::span<const double> a);

// scipy.signal.filtfilt(b, a, x) with default arguments. Errors when x has padlen samples or
// fewer, and for a[0] == 0. A NaN anywhere makes every output NaN (as in scipy): fill gaps first.
io::Result<std::vector<double>> filtfilt(std::span<const double> b, std::span<const double> a,
                                         std::span<const double> x);
io::Result<std::vector<double>> filtfilt(const TransferFunction& tf, std::span<const double> x);

// filtfilt(tf, x) of several signals of one length, each replaced in place by its result, bit for
// bit the same as one at a time. Up to four third-order filters run interleaved: each sample of
// the recursion waits on the one before, so a single signal leaves the FPU mostly idle.
// Returns an empty string, or the reason (as filtfilt's error) when the signals cannot be filtered.
std::string filtfilt_in_place(const TransferFunction& tf,
                              std::span<const std::span<double>> signals);

}  // namespace holostep::stance
