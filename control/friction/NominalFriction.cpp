#include <hydrosim/control/friction/NominalFriction.h>

#include <stdexcept>

namespace hydrosim {

NominalFriction::NominalFriction(const NominalFrictionParameters& p, double mass_kg) : p_(p), mass_kg_(mass_kg) {
    if (!(mass_kg > 0)) throw std::invalid_argument("NominalFriction: design mass must be > 0 kg");
}

} // namespace hydrosim
