// SPDX-License-Identifier: Apache-2.0
#pragma once
// The stiffness a scenario's plant puts on its integrator, checked before the run: an analysis of
// the physics, apart from the file readers, which only hand it the fields it may blame.
#include <hydrosim/input/ScenarioElements.h> // PlantFields
#include <hydrosim/input/ScenarioSpec.h>
#include <hydrosim/input/XmlSchema.h> // Field

namespace hydrosim {

// A plant whose fastest time scale would take the integrator more steps a sample than the run
// may take (kMaxStepsPerSample) is refused here, naming why, rather than stopped by the budget
// after a while (or, beyond 10^5 steps between two samples, before it reaches a sample). The
// steps are stability's lower bound for an explicit scheme, rate Ts / 2.5, so what is refused
// could not run; a plant below it may still exceed the budget at run time (stiff only at times,
// such as the bristle damping (sigma1 + sigma2)/M at rest, or through the error control).
// f: the plant's fields as read; ts and integrator: the scenario's, named in the message.
void checkTimeScales(const ScenarioSpec& s, const PlantFields& f, const Field& ts, const Field& integrator);

} // namespace hydrosim
