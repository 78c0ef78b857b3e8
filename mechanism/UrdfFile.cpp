// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/mechanism/UrdfFile.h>

#include <hydrosim/mechanism/UrdfReader.h>
#include <hydrosim/input/ScenarioLoader.h> // InputError
#include <hydrosim/input/XmlFile.h>

namespace hydrosim {

UrdfMechanism loadUrdf(const std::string& file) {
    std::string text, why;
    if (!readInputFile(file, text, why)) throw InputError(file + ": cannot read the URDF file: " + why);
    return parseUrdf(text, file);
}

UrdfMechanism parseUrdf(const std::string& xmlText, const std::string& fileName) {
    urdf_reader::UrdfContents c = urdf_reader::read(xmlText, fileName);
    return UrdfMechanism::fromParts(std::move(c.name), fileName, std::move(c.links), std::move(c.joints), c.robotLine);
}

} // namespace hydrosim
