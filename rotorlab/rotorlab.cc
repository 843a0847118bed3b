// The shared library's own translation unit: it includes the umbrella header, so building the
// library proves <rotorlab/rotorlab.h> compiles on its own.
#include "rotorlab/rotorlab.h"
