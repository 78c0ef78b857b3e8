// SPDX-License-Identifier: Apache-2.0
#pragma once
// Reading and validating a URDF file for UrdfMechanism (internal: urdfdom and tinyxml2 stay in
// UrdfReader.cpp): its links and joints in tree order. mechanism/UrdfFile.h is the public side.
#include <hydrosim/mechanism/UrdfFile.h>
#include <hydrosim/run/UrdfMechanism.h>

#include <string>
#include <vector>

namespace hydrosim {
namespace urdf_reader {

// What a URDF file holds, checked as UrdfMechanism.h describes.
struct UrdfContents {
    std::string name; // <robot name>
    int robotLine = 0; // of the <robot> element
    std::vector<UrdfLink> links; // tree order, root first
    std::vector<UrdfJoint> joints; // tree order
    std::vector<UrdfInertiaBalance> balanced; // with UrdfOptions::balanceInertia: what it changed
};

// Reads and validates the URDF text; InputError for any problem, naming fileNameForMessages.
UrdfContents read(const std::string& xmlText, const std::string& fileNameForMessages, const UrdfOptions& options = {});

} // namespace urdf_reader
} // namespace hydrosim
