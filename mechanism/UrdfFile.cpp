// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/mechanism/UrdfFile.h>

#include <hydrosim/mechanism/UrdfReader.h>
#include <hydrosim/input/ScenarioLoader.h> // InputError
#include <hydrosim/input/XmlFile.h>

namespace hydrosim {

UrdfMechanism loadUrdf(const std::string& file, const UrdfOptions& options) {
    std::string text, why;
    if (!readInputFile(file, text, why)) throw InputError(file + ": cannot read the URDF file: " + why);
    return parseUrdf(text, file, options);
}

UrdfMechanism parseUrdf(const std::string& xmlText, const std::string& fileName, const UrdfOptions& options,
                        std::vector<UrdfInertiaBalance>* balanced) {
    urdf_reader::UrdfContents c = urdf_reader::read(xmlText, fileName, options);
    if (balanced) *balanced = std::move(c.balanced);
    return UrdfMechanism::fromParts(std::move(c.name), fileName, std::move(c.links), std::move(c.joints), c.robotLine);
}

} // namespace hydrosim
