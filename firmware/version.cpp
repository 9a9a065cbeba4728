#include "firmware/version.hpp"

namespace ns::fw {

const char* firmwareVersion() {
    return "0.1.0";
}

}  // namespace ns::fw
