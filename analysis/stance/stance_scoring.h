// Scores detected stances against reference contacts (force plates, labelled events): what
// `holostep calibrate` sweeps thresholds by, and what the validation reports.
#pragma once

#include <string>
#include <vector>

#include "analysis/stance/take.h"

namespace holostep::stance {

struct ReferenceContact {
  Foot foot = Foot::kLeft;
  double start_s = 0.0;
  double end_s = 0.0;
  bool complete = true;  // false: cut by the record's start or end
};

struct StanceScore {
  int reference = 0;       // complete reference contacts
  int contained = 0;       // ... containing exactly one seed stance of the same foot
  int spanning = 0;        // seed stances spanning two reference contacts
  int true_positive = 0;   // reference contacts overlapped by a stance of the same foot
  int false_positive = 0;  // stances inside the reference's time range matching no contact
  int false_negative = 0;
  std::vector<double> start_error_s;  // contact_start - reference start, per matched contact
  std::vector<double> end_error_s;    // contact_end - reference end
  double f1() const;
  double containment() const { return reference > 0 ? double(contained) / reference : 0.0; }
};

// tolerance_s widens the reference contact at both ends for the containment test (20 ms).
StanceScore score_stances(const std::vector<Stance>& stances,
                          const std::vector<ReferenceContact>& reference, double tolerance_s);
// Adds b into a (pooled over takes).
void accumulate(StanceScore& a, const StanceScore& b);
double median(std::vector<double> v);

}  // namespace holostep::stance
