// SPDX-License-Identifier: Apache-2.0
#pragma once
// URDF files read and checked into run/UrdfMechanism (with urdfdom, which stays in this layer):
// every error an InputError "FILE:LINE: <joint name='j'> attribute 'type': expected ..., got '...'".
#include <hydrosim/run/UrdfMechanism.h>

#include <string>

namespace hydrosim {

// Reads and validates a URDF file; InputError for any problem (also an unreadable file).
UrdfMechanism loadUrdf(const std::string& file);
// As loadUrdf, on text already read; fileNameForMessages names it in messages.
UrdfMechanism parseUrdf(const std::string& xmlText, const std::string& fileNameForMessages);

} // namespace hydrosim
