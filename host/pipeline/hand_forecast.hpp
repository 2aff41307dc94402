#pragma once
// The hand the planner avoids: the latest measurement and the predictor's forecast, each step
// inflated so that a plan that keeps d_safe from the spheres keeps it from the real hand.
#include <Eigen/Core>

#include "planning/motion_planner.hpp"
#include "prediction/hand_predictor.hpp"

namespace hri::pipeline {

// Allocation-free; `scratch` holds kMaxPredictionSteps positions. Step 0 is the measurement;
// every step is inflated by the hand radius and by the reaction margin: the hand's travel during
// one reaction (one camera frame and one planning period) at the predictor's first-step speed;
// steps 1..N also by the predictor's validated error radius. Without enough history the hand may
// be anywhere a 2 m/s reach takes it, bounded at 0.4 m so that the robot is not frozen forever.
planning::HandForecast inflatedHandForecast(prediction::HandPredictor& predictor,
                                            const Eigen::Vector3d& last_obs, double hand_radius_m,
                                            double camera_period_s, double dt, int horizon,
                                            Eigen::Vector3d* scratch);

}  // namespace hri::pipeline
