#include "rotorlab/version.h"

namespace rotorlab {

std::string VersionString() {
  return ROTORLAB_VERSION_STRING;
}

}  // namespace rotorlab
