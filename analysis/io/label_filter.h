// Which points (C3D), markers (TRC) or joints (BVH) of a file a reader decodes. Either a test per
// label, or a choice made on the whole list of the file's labels: "keep what a marker set can use"
// is the second kind once the last rule (feet by position) may need every point of a file whose
// labels fit no set.
#pragma once

#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace holostep::io {

class LabelFilter {
 public:
  using PerLabel = std::function<bool(const std::string& label)>;
  using PerFile = std::function<std::vector<char>(const std::vector<std::string>& labels)>;

  LabelFilter() = default;  // keeps everything
  // Any callable taking a label (the common case: a lambda).
  template <typename F,
            typename = std::enable_if_t<!std::is_same_v<std::decay_t<F>, LabelFilter> &&
                                        std::is_invocable_r_v<bool, F&, const std::string&>>>
  LabelFilter(F keep) : per_label_(std::move(keep)) {}  // NOLINT(google-explicit-constructor)
  // A choice on the whole list; `per_label` answers for one label asked alone.
  static LabelFilter whole_file(PerLabel per_label, PerFile per_file) {
    LabelFilter f;
    f.per_label_ = std::move(per_label);
    f.per_file_ = std::move(per_file);
    return f;
  }

  explicit operator bool() const { return per_label_ || per_file_; }
  bool operator()(const std::string& label) const { return !per_label_ || per_label_(label); }
  // One flag per label (1 = keep), for a file whose labels are `labels`.
  std::vector<char> select(const std::vector<std::string>& labels) const {
    if (per_file_) return per_file_(labels);
    std::vector<char> keep(labels.size(), 1);
    if (per_label_) {
      for (std::size_t i = 0; i < labels.size(); ++i) keep[i] = per_label_(labels[i]) ? 1 : 0;
    }
    return keep;
  }

 private:
  PerLabel per_label_;
  PerFile per_file_;
};

}  // namespace holostep::io
