#pragma once
// Version of the onboard flight stack, reported over the link and in simulator output.

namespace ns::fw {

const char* firmwareVersion();

}  // namespace ns::fw
