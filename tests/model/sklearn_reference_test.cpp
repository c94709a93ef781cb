// The fitter against scikit-learn 1.2.1 (tests/fixtures/sklearn_model_reference.json, made by
// tests/tools/make_sklearn_model_reference.py): the per-bin QDA within 1e-9, fitted by the
// analysis and predicted by the runtime from the model file; the penalised softmax regression
// within 1e-6 (scikit-learn's newton-cg stops at a gradient of 1e-8).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "analysis/model/model_writer.h"
#include "analysis/model/qda.h"
#include "analysis/model/softmax_regression.h"
#include "runtime/model/model_loader.h"
#include "tests/support/shared_data.h"

namespace holostep::model {
namespace {

using nlohmann::json;

json reference() {
  std::ifstream in(test::source_path("tests/fixtures/sklearn_model_reference.json"));
  EXPECT_TRUE(in.good());
  return json::parse(in);
}

std::vector<QdaSample> samples_of(const json& c) {
  std::vector<QdaSample> s;
  for (std::size_t i = 0; i < c["x"].size(); ++i) {
    s.push_back({c["x"][i][0].get<double>(), c["x"][i][1].get<double>(),
                 c["labels"][i].get<std::string>() == "left" ? 0 : 1});
  }
  return s;
}

TEST(SklearnReference, QdaFitEqualsScikitLearn) {
  const json ref = reference();
  int compared = 0;
  for (const json& c : ref["qda"]) {
    const std::vector<QdaSample> s = samples_of(c);
    for (const json& f : c["fits"]) {
      QdaSettings settings;
      settings.reg_param = f["reg_param"].get<double>();
      const QdaFit q = fit_qda(s, settings);
      const std::string what = c["name"].get<std::string>() + " reg " + f["reg_param"].dump();
      ASSERT_TRUE(q.fitted) << what << ": " << q.reason;
      for (int k = 0; k < 2; ++k) {
        EXPECT_NEAR(q.classes[k].prior, f["priors"][k].get<double>(), 1e-15) << what;
        for (int j = 0; j < 2; ++j) {
          EXPECT_NEAR(q.classes[k].mean[j], f["means"][k][j].get<double>(), 1e-15) << what;
          const double s_ref = f["scalings"][k][j].get<double>();
          EXPECT_NEAR(q.classes[k].scalings[j], s_ref, 1e-12 * std::max(1.0, s_ref)) << what;
        }
        // The axes' signs are arbitrary; the covariance they make is not.
        for (int i = 0; i < 2; ++i) {
          for (int j = 0; j < 2; ++j) {
            double cov = 0.0;
            for (int a = 0; a < 2; ++a) {
              cov += q.classes[k].rotation[i][a] * q.classes[k].scalings[a] *
                     q.classes[k].rotation[j][a];
            }
            EXPECT_NEAR(cov, f["covariance"][k][i][j].get<double>(), 1e-12) << what;
          }
        }
      }
      for (std::size_t g = 0; g < c["grid"].size(); ++g) {
        const double x = c["grid"][g][0].get<double>();
        const double y = c["grid"][g][1].get<double>();
        const double d_ref = f["decision"][g].get<double>();
        // scikit-learn's two-class decision is d_right - d_left.
        const double d = -qda_logit_left(q, x, y);
        EXPECT_NEAR(d, d_ref, 1e-9 * std::max(1.0, std::fabs(d_ref))) << what;
        const double p = 1.0 / (1.0 + std::exp(-qda_logit_left(q, x, y)));
        EXPECT_NEAR(p, f["p_left"][g].get<double>(), 1e-9) << what;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 1000);
}

// The same QDA written into a model file and answered by the runtime loader and queries.
TEST(SklearnReference, RuntimeQdaFromTheModelFileEqualsScikitLearn) {
  const json ref = reference();
  const json& c = ref["qda"][0];
  const std::vector<QdaSample> s = samples_of(c);
  for (const json& f : c["fits"]) {
    std::vector<EpisodeSample> episodes;
    ModelFit fit;
    fit.population.foot.predictor.predictor = runtime::FootPredictor::kQda;
    QdaSettings settings;
    settings.reg_param = f["reg_param"].get<double>();
    for (int b = 0; b < kBinCount; ++b) fit.population.foot.predictor.qda[b] = fit_qda(s, settings);
    fit.population.foot.predictor.reg_param = settings.reg_param;
    // Every cell covered, so the runtime answers with the QDA everywhere on the grid.
    fit.population.coverage.ring_outer_bh = {0.05, 0.3, 0.8};
    fit.population.coverage.sectors = 8;
    fit.population.coverage.counts.assign(8 * 3 * 8, 1);
    const std::string text = model_to_json(fit, FitProvenance{});
    auto m = runtime::load_model_buffer(text, "qda.json");
    ASSERT_TRUE(m.ok()) << m.error().message();
    for (std::size_t g = 0; g < c["grid"].size(); ++g) {
      const runtime::ModelTarget t{c["grid"][g][0].get<double>(), c["grid"][g][1].get<double>(),
                                   0.0};
      ASSERT_TRUE(runtime::covers(*m.value(), runtime::kPopulation, t));
      EXPECT_NEAR(runtime::predict_p_left(*m.value(), runtime::kPopulation, t),
                  f["p_left"][g].get<double>(), 1e-9);
    }
  }
}

TEST(SklearnReference, RefusesWhatScikitLearnCannotFit) {
  std::vector<QdaSample> one = {{0.1, 0.1, 0}, {0.2, 0.1, 0}, {0.3, 0.2, 1}};
  EXPECT_FALSE(fit_qda(one, QdaSettings{}).fitted);  // a 1-sample class
  std::vector<QdaSample> left_only = {{0.1, 0.1, 0}, {0.2, 0.1, 0}, {0.3, 0.2, 0}};
  const QdaFit q = fit_qda(left_only, QdaSettings{});
  EXPECT_FALSE(q.fitted);
  EXPECT_NE(q.reason.find("one class"), std::string::npos);
  // Two samples a class: only with regularisation (scikit-learn divides by ~0 otherwise).
  std::vector<QdaSample> two = {{0.1, 0.1, 0}, {0.2, 0.15, 0}, {0.3, 0.2, 1}, {0.35, 0.1, 1}};
  EXPECT_FALSE(fit_qda(two, QdaSettings{}).fitted);
  QdaSettings reg;
  reg.reg_param = 0.01;
  EXPECT_TRUE(fit_qda(two, reg).fitted);
}

TEST(SklearnReference, SoftmaxRegressionEqualsScikitLearn) {
  const json ref = reference();
  for (const json& c : ref["logistic"]) {
    const int n = static_cast<int>(c["x"].size());
    const int cols = static_cast<int>(c["x"][0].size());
    Eigen::MatrixXd x(n, cols);
    std::vector<int> y;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < cols; ++j) x(i, j) = c["x"][i][j].get<double>();
      y.push_back(c["y"][i].get<int>());
    }
    const int classes = c["classes"].get<int>();
    for (const json& f : c["fits"]) {
      const SoftmaxFit fit = fit_softmax(x, y, classes, f["penalty"].get<double>());
      EXPECT_TRUE(fit.converged);
      for (int i = 0; i < n; ++i) {
        const Eigen::VectorXd p = softmax_probabilities(fit.coef, x.row(i).transpose());
        for (int k = 0; k < classes; ++k) {
          EXPECT_NEAR(p(k), f["probabilities"][i][k].get<double>(), 1e-6)
              << c["name"] << " penalty " << f["penalty"] << " row " << i;
        }
      }
    }
  }
}

}  // namespace
}  // namespace holostep::model
