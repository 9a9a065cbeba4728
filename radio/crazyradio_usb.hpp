#pragma once
// Crazyradio PA and Crazyradio 2.0 over libusb-1.0 (VID 0x1915, PID 0x7777): enumeration, hotplug,
// open by index or serial, the vendor requests and the status byte (docs/crtp.md,
// docs/protocol.md). The 2.0's inline mode (settings carried with each packet) is used for
// transfer() when the firmware has it. Failures at open are exceptions (CrazyradioError) with a
// message that says what to do; once open, every failure is a DongleError value: an unplugged
// dongle gives Disconnected, never a crash or a hang (every USB call has a timeout).
#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "radio/dongle.hpp"
#include "radio/uri.hpp"

struct libusb_context;
struct libusb_device_handle;

namespace ns::radio {

inline constexpr uint16_t kCrazyradioVid = 0x1915;
inline constexpr uint16_t kCrazyradioPid = 0x7777;

// The rule that gives non-root users access (bitcraze's documented udev rule).
inline constexpr const char* kCrazyradioUdevRule =
    "SUBSYSTEM==\"usb\", ATTRS{idVendor}==\"1915\", ATTRS{idProduct}==\"7777\", MODE=\"0664\", "
    "GROUP=\"plugdev\"";
inline constexpr const char* kCrazyradioUdevFile = "/etc/udev/rules.d/99-crazyradio.rules";
// Full hint: the rule, its file, how to reload, and the plugdev group.
std::string udevHint();

class CrazyradioError : public std::runtime_error {
public:
    enum class Kind : uint8_t { NoDongle, NotFound, PermissionDenied, Busy, Usb };
    CrazyradioError(Kind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
    Kind kind() const { return kind_; }

private:
    Kind kind_;
};

struct CrazyradioDeviceInfo {
    unsigned index = 0;  // enumeration order, what radio://<index>/... refers to
    uint8_t bus = 0;
    uint8_t device_address = 0;
    std::string port_path;  // e.g. "1-2.3"
    uint16_t bcd_device = 0;
    DongleModel model = DongleModel::CrazyradioPA;
    std::string serial;   // empty if the device could not be opened to read it
    std::string product;  // ditto
    bool accessible = false;
    std::string access_error;  // why it could not be opened (permissions, busy)
};

// One libusb context per process, shared by dongles and hotplug watchers.
class UsbContext {
public:
    static std::shared_ptr<UsbContext>
    shared();  // throws CrazyradioError(Usb) if libusb_init fails
    ~UsbContext();
    libusb_context* get() const { return ctx_; }

private:
    UsbContext();
    libusb_context* ctx_ = nullptr;
};

class CrazyradioUsb final : public Dongle {
public:
    static std::vector<CrazyradioDeviceInfo> enumerate();
    static std::unique_ptr<CrazyradioUsb> open(unsigned index);
    static std::unique_ptr<CrazyradioUsb> openSerial(const std::string& serial);
    // Index, serial, or the first dongle that can be opened ('*').
    static std::unique_ptr<CrazyradioUsb> open(const DongleSelector& selector);
    ~CrazyradioUsb() override;

    const CrazyradioDeviceInfo& device() const { return device_; }

protected:
    DongleError doSetChannel(uint8_t channel) override;
    DongleError doSetDataRate(DataRate rate) override;
    DongleError doSetAddress(uint64_t address) override;
    DongleError doSetPower(RadioPower power) override;
    DongleError doSetArc(uint8_t arc) override;
    DongleError doSetArd(uint8_t ard) override;
    DongleError doSetAckEnable(bool enable) override;
    DongleError doSetContinuousCarrier(bool on) override;
    SendResult doSend(std::span<const uint8_t> bytes) override;
    SendResult doSendInline(const RadioSettings& s, std::span<const uint8_t> bytes) override;
    DongleInfo doInfo() const override;
    bool doPresent() const override;

private:
    CrazyradioUsb(std::shared_ptr<UsbContext> ctx, libusb_device_handle* handle,
                  CrazyradioDeviceInfo device);
    DongleError vendorOut(uint8_t request, uint16_t value, uint16_t index,
                          std::span<const uint8_t> data = {});
    // Radio-setting requests also switch inline mode off on the 2.0.
    DongleError radioSetting(uint8_t request, uint16_t value, std::span<const uint8_t> data = {});
    DongleError mapError(int libusb_rc);
    bool probeInlineMode();

    std::shared_ptr<UsbContext> ctx_;
    libusb_device_handle* handle_ = nullptr;
    CrazyradioDeviceInfo device_;
    DongleInfo info_;
    bool gone_ = false;
    bool inline_active_ = false;
    bool ack_enabled_ = true;
    uint8_t arc_ = 3;
};

// Arrival/removal of Crazyradios while the program runs (libusb hotplug, where supported).
class CrazyradioHotplug {
public:
    enum class Event : uint8_t { Arrived, Left };
    using Callback = std::function<void(Event, const CrazyradioDeviceInfo&)>;

    static bool supported();
    // Registers and starts an event thread; `enumerate_existing` reports present dongles as
    // arrivals first. Throws CrazyradioError(Usb) if hotplug is unsupported or registration fails.
    explicit CrazyradioHotplug(Callback callback, bool enumerate_existing = true);
    ~CrazyradioHotplug();
    CrazyradioHotplug(const CrazyradioHotplug&) = delete;
    CrazyradioHotplug& operator=(const CrazyradioHotplug&) = delete;

    void dispatch(Event e, const CrazyradioDeviceInfo& info);  // called from the libusb callback

private:
    std::shared_ptr<UsbContext> ctx_;
    Callback callback_;
    int handle_ = 0;
    std::atomic<bool> running_{true};
    std::thread thread_;
};

}  // namespace ns::radio
