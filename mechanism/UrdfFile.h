// SPDX-License-Identifier: Apache-2.0
#pragma once
// URDF files read and checked into run/UrdfMechanism (with urdfdom, which stays in this layer):
// every error an InputError "FILE:LINE: <joint name='j'> attribute 'type': expected ..., got '...'".
#include <hydrosim/run/UrdfMechanism.h>

#include <string>
#include <vector>

namespace hydrosim {

// How a file's faults may be repaired instead of refused.
struct UrdfOptions {
    // A link's principal moments of inertia that break the triangle inequality (one larger than
    // the other two together, which no mass distribution has: CAD exports and hand edits write
    // them) are replaced by their mean, which keeps their sum, the inertia's trace, and makes the
    // inertia about the centre of mass isotropic. As MuJoCo's compiler option balanceinertia, an
    // opt-in; a negative principal moment stays refused.
    bool balanceInertia = false;
};

// Reads and validates a URDF file; InputError for any problem (also an unreadable file).
UrdfMechanism loadUrdf(const std::string& file, const UrdfOptions& options = {});
// As loadUrdf, on text already read; fileNameForMessages names it in messages. balanced, if not
// null, receives what options repaired.
UrdfMechanism parseUrdf(const std::string& xmlText, const std::string& fileNameForMessages,
                        const UrdfOptions& options = {}, std::vector<UrdfInertiaBalance>* balanced = nullptr);

} // namespace hydrosim
