#include "cca/regression.h"

#include <limits>
#include <sstream>
#include <stdexcept>

namespace cca {
namespace {

void CheckWidth(const char* caller, Eigen::Index got, Eigen::Index want) {
  if (got == want) return;
  std::ostringstream message;
  message << caller << ": residual length " << got << ", model expects "
          << want;
  throw std::invalid_argument(message.str());
}

double RelativeError(const Eigen::MatrixXd& predicted,
                     const Eigen::MatrixXd& outputs) {
  const double scale = outputs.norm();
  const double error = (predicted - outputs).norm();
  if (scale > 0.0) return error / scale;
  return error == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
}

void CheckRows(Eigen::Index inputs, Eigen::Index outputs) {
  if (inputs == outputs) return;
  std::ostringstream message;
  message << "relative_prediction_error: " << inputs << " input rows but "
          << outputs << " output rows";
  throw std::invalid_argument(message.str());
}

}  // namespace

Eigen::RowVectorXf RegressionModel::predict(
    const Eigen::RowVectorXf& residual) const {
  CheckWidth("RegressionModel::predict", residual.size(), G.rows());
  return (residual - input_mean) * G + output_mean;
}

Eigen::MatrixXf RegressionModel::predict_rows(
    const Eigen::MatrixXf& residuals) const {
  CheckWidth("RegressionModel::predict_rows", residuals.cols(), G.rows());
  Eigen::MatrixXf out = residuals * G;
  out.rowwise() += bias();
  return out;
}

Eigen::RowVectorXf RegressionModel::bias() const {
  return output_mean - input_mean * G;
}

double relative_prediction_error(const RegressionModel& model,
                                 const Eigen::MatrixXd& inputs,
                                 const Eigen::MatrixXd& outputs) {
  CheckWidth("relative_prediction_error", inputs.cols(), model.G.rows());
  CheckRows(inputs.rows(), outputs.rows());
  Eigen::MatrixXd predicted = inputs * model.G.cast<double>();
  predicted.rowwise() += model.output_mean.cast<double>() -
                         model.input_mean.cast<double>() *
                             model.G.cast<double>();
  return RelativeError(predicted, outputs);
}

double relative_prediction_error(const RegressionModel& model,
                                 const Eigen::MatrixXf& inputs,
                                 const Eigen::MatrixXd& outputs) {
  CheckRows(inputs.rows(), outputs.rows());
  return RelativeError(model.predict_rows(inputs).cast<double>(), outputs);
}

}  // namespace cca
