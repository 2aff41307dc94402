#include "pipeline/hand_forecast.hpp"

#include <algorithm>

namespace hri::pipeline {

planning::HandForecast inflatedHandForecast(prediction::HandPredictor& predictor,
                                            const Eigen::Vector3d& last_obs, double hand_radius_m,
                                            double camera_period_s, double dt, int horizon,
                                            Eigen::Vector3d* scratch) {
  planning::HandForecast f;
  f.present = true;
  f.center[0] = last_obs;
  const bool ok = predictor.predict(dt, horizon, scratch);
  // The plan made now takes effect until the next one: the hand may move on for one camera
  // frame and one planning period before the robot reacts. Inflate by that at its speed.
  const double hand_speed = ok ? predictor.firstStepSpeed(last_obs, dt, scratch) : 0.0;
  const double reaction_margin = hand_speed * (camera_period_s + dt);
  f.radius[0] = hand_radius_m + reaction_margin;
  for (int k = 0; k < horizon; ++k) {
    f.center[k + 1] = ok ? scratch[k] : last_obs;
    f.radius[k + 1] = hand_radius_m + (ok ? predictor.uncertaintyRadius(k) + reaction_margin
                                          : std::min(2.0 * (k + 1) * dt, 0.4));
  }
  return f;
}

}  // namespace hri::pipeline
