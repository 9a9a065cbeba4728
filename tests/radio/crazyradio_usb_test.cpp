#include "radio/crazyradio_usb.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>

using namespace ns::radio;

TEST(CrazyradioUsb, UdevHintNamesTheRuleAndItsFile) {
    const std::string hint = udevHint();
    EXPECT_NE(
        hint.find("SUBSYSTEM==\"usb\", ATTRS{idVendor}==\"1915\", ATTRS{idProduct}==\"7777\", "
                  "MODE=\"0664\", GROUP=\"plugdev\""),
        std::string::npos);
    EXPECT_NE(hint.find("/etc/udev/rules.d/99-crazyradio.rules"), std::string::npos);
    EXPECT_NE(hint.find("plugdev"), std::string::npos);
}

// This machine has no USB devices; on one with dongles the second branch checks the listing.
TEST(CrazyradioUsb, EnumerationAndOpenGiveClearAnswers) {
    const auto radios = CrazyradioUsb::enumerate();
    if (radios.empty()) {
        try {
            CrazyradioUsb::open(0u);
            FAIL() << "open must throw without a dongle";
        } catch (const CrazyradioError& e) {
            EXPECT_EQ(e.kind(), CrazyradioError::Kind::NoDongle);
            const std::string what = e.what();
            EXPECT_NE(what.find("no Crazyradio found"), std::string::npos) << what;
            EXPECT_NE(what.find("1915:7777"), std::string::npos) << what;
            EXPECT_NE(what.find("99-crazyradio.rules"), std::string::npos) << what;
        }
        EXPECT_THROW(CrazyradioUsb::openSerial("E3EA63F0D6"), CrazyradioError);
        EXPECT_THROW(CrazyradioUsb::open(parseUri("radio://*/80/2M").dongle), CrazyradioError);
    } else {
        for (std::size_t i = 0; i < radios.size(); ++i) {
            EXPECT_EQ(radios[i].index, i);
            EXPECT_TRUE(radios[i].accessible || !radios[i].access_error.empty());
        }
        try {
            CrazyradioUsb::open(static_cast<unsigned>(radios.size()));
            FAIL() << "open beyond the count must throw";
        } catch (const CrazyradioError& e) {
            EXPECT_EQ(e.kind(), CrazyradioError::Kind::NotFound);
        }
    }
}

TEST(CrazyradioUsb, HotplugWatcherStartsAndStopsPromptly) {
    if (!CrazyradioHotplug::supported()) {
        EXPECT_THROW(
            CrazyradioHotplug([](CrazyradioHotplug::Event, const CrazyradioDeviceInfo&) {}),
            CrazyradioError);
        return;
    }
    std::atomic<int> arrivals{0};
    const auto present = CrazyradioUsb::enumerate().size();
    const auto t0 = std::chrono::steady_clock::now();
    {
        CrazyradioHotplug watcher([&](CrazyradioHotplug::Event e, const CrazyradioDeviceInfo&) {
            if (e == CrazyradioHotplug::Event::Arrived) {
                ++arrivals;
            }
        });
    }
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(1));
    // Existing dongles are reported as arrivals during registration.
    EXPECT_EQ(static_cast<std::size_t>(arrivals.load()), present);
}
