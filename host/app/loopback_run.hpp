#pragma once
// `hri run --bus loopback`: the host loop against the executor and simulated drives of hil/ in
// this process. Composed here (host/app), where programs are put together, so that host/link
// (the real host loop) does not depend on the test equipment.
#include "link/host_run.hpp"

namespace hri::app {

link::RunReport runLoopback(const link::RunConfig& config);

}  // namespace hri::app
