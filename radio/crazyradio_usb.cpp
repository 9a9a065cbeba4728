#include "radio/crazyradio_usb.hpp"

#include <libusb.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <mutex>

namespace ns::radio {
namespace {

// Vendor requests (docs/crtp.md, docs/protocol.md).
constexpr uint8_t kSetRadioChannel = 0x01;
constexpr uint8_t kSetRadioAddress = 0x02;
constexpr uint8_t kSetDataRate = 0x03;
constexpr uint8_t kSetRadioPower = 0x04;
constexpr uint8_t kSetRadioArd = 0x05;
constexpr uint8_t kSetRadioArc = 0x06;
constexpr uint8_t kAckEnable = 0x10;
constexpr uint8_t kSetContCarrier = 0x20;
constexpr uint8_t kSetInlineMode = 0x23;  // Crazyradio 2.0 only

constexpr uint8_t kEndpointOut = 0x01;
constexpr uint8_t kEndpointIn = 0x81;
constexpr uint8_t kVendorOut = 0x40;  // host-to-device | vendor | device recipient
constexpr unsigned kControlTimeout_ms = 1000;
constexpr unsigned kBulkOutTimeout_ms = 100;
// Worst case on air is 16 attempts x 4 ms ARD; the rest is USB scheduling slack.
constexpr unsigned kBulkInTimeout_ms = 250;

std::string upper(std::string s) {
    for (char& c : s) {
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    return s;
}

std::string noDongleMessage() {
    return "no Crazyradio found (USB 1915:7777). Plug in a Crazyradio PA or 2.0; if one is "
           "plugged in and still not listed, check `lsusb` and the udev rule:\n" +
           udevHint();
}

DongleModel modelOf(uint16_t bcd, const std::string& product) {
    if (product.find("2.0") != std::string::npos) {
        return DongleModel::Crazyradio2;
    }
    // PA firmware reports 0.x or 99.55 (double-broadcast builds); the 2.0 reports its major.
    const unsigned major = bcd >> 8;
    return major == 0 || major == 0x99 ? DongleModel::CrazyradioPA : DongleModel::Crazyradio2;
}

std::string portPathOf(libusb_device* dev) {
    std::array<uint8_t, 8> ports{};
    const int n = libusb_get_port_numbers(dev, ports.data(), static_cast<int>(ports.size()));
    std::string path = std::to_string(libusb_get_bus_number(dev));
    for (int i = 0; i < n; ++i) {
        path += i == 0 ? '-' : '.';
        path += std::to_string(ports[static_cast<std::size_t>(i)]);
    }
    return path;
}

std::string stringDescriptor(libusb_device_handle* h, uint8_t index) {
    if (index == 0) {
        return {};
    }
    std::array<unsigned char, 128> buf{};
    const int n =
        libusb_get_string_descriptor_ascii(h, index, buf.data(), static_cast<int>(buf.size()));
    if (n <= 0) {
        return {};
    }
    return std::string(reinterpret_cast<const char*>(buf.data()), static_cast<std::size_t>(n));
}

CrazyradioDeviceInfo describe(libusb_device* dev, const libusb_device_descriptor& d,
                              unsigned index) {
    CrazyradioDeviceInfo info;
    info.index = index;
    info.bus = libusb_get_bus_number(dev);
    info.device_address = libusb_get_device_address(dev);
    info.port_path = portPathOf(dev);
    info.bcd_device = d.bcdDevice;
    info.model = modelOf(d.bcdDevice, {});
    return info;
}

std::string accessMessage(int rc, const CrazyradioDeviceInfo& info) {
    if (rc == LIBUSB_ERROR_ACCESS) {
        return "permission denied opening Crazyradio at USB " + info.port_path +
               ". Give your user access with a udev rule:\n" + udevHint();
    }
    if (rc == LIBUSB_ERROR_BUSY) {
        return "Crazyradio at USB " + info.port_path +
               " is in use by another program (cfclient, another station?)";
    }
    return std::string("cannot open Crazyradio at USB ") + info.port_path + ": " +
           libusb_error_name(rc);
}

CrazyradioError::Kind kindOf(int rc) {
    if (rc == LIBUSB_ERROR_ACCESS) {
        return CrazyradioError::Kind::PermissionDenied;
    }
    if (rc == LIBUSB_ERROR_BUSY) {
        return CrazyradioError::Kind::Busy;
    }
    return CrazyradioError::Kind::Usb;
}

// All Crazyradios in enumeration order, each with a reference held (caller unrefs).
std::vector<std::pair<libusb_device*, libusb_device_descriptor>> listRadios(libusb_context* ctx) {
    libusb_device** list = nullptr;
    const ssize_t n = libusb_get_device_list(ctx, &list);
    if (n < 0) {
        throw CrazyradioError(
            CrazyradioError::Kind::Usb,
            std::string("libusb_get_device_list: ") + libusb_error_name(static_cast<int>(n)));
    }
    std::vector<std::pair<libusb_device*, libusb_device_descriptor>> out;
    for (ssize_t i = 0; i < n; ++i) {
        libusb_device_descriptor d{};
        if (libusb_get_device_descriptor(list[i], &d) == 0 && d.idVendor == kCrazyradioVid &&
            d.idProduct == kCrazyradioPid) {
            out.emplace_back(libusb_ref_device(list[i]), d);
        }
    }
    libusb_free_device_list(list, 1);
    return out;
}

std::mutex g_context_mutex;
std::weak_ptr<UsbContext> g_context;

}  // namespace

std::string udevHint() {
    return std::string("  echo '") + kCrazyradioUdevRule + "' | sudo tee " + kCrazyradioUdevFile +
           "\n  sudo udevadm control --reload-rules && sudo udevadm trigger\n"
           "  sudo usermod -aG plugdev $USER   (then log out and in, and replug the dongle)";
}

UsbContext::UsbContext() {
    const int rc = libusb_init(&ctx_);
    if (rc != 0) {
        ctx_ = nullptr;
        throw CrazyradioError(CrazyradioError::Kind::Usb,
                              std::string("libusb_init failed: ") + libusb_error_name(rc));
    }
}

UsbContext::~UsbContext() {
    if (ctx_ != nullptr) {
        libusb_exit(ctx_);
    }
}

std::shared_ptr<UsbContext> UsbContext::shared() {
    std::lock_guard lock(g_context_mutex);
    if (auto c = g_context.lock()) {
        return c;
    }
    std::shared_ptr<UsbContext> c(new UsbContext());
    g_context = c;
    return c;
}

std::vector<CrazyradioDeviceInfo> CrazyradioUsb::enumerate() {
    const auto ctx = UsbContext::shared();
    std::vector<CrazyradioDeviceInfo> out;
    unsigned index = 0;
    for (auto& [dev, desc] : listRadios(ctx->get())) {
        CrazyradioDeviceInfo info = describe(dev, desc, index++);
        libusb_device_handle* h = nullptr;
        const int rc = libusb_open(dev, &h);
        if (rc == 0) {
            info.accessible = true;
            info.serial = upper(stringDescriptor(h, desc.iSerialNumber));
            info.product = stringDescriptor(h, desc.iProduct);
            info.model = modelOf(desc.bcdDevice, info.product);
            libusb_close(h);
        } else {
            info.access_error = accessMessage(rc, info);
        }
        libusb_unref_device(dev);
        out.push_back(std::move(info));
    }
    return out;
}

std::unique_ptr<CrazyradioUsb> CrazyradioUsb::open(unsigned index) {
    DongleSelector s;
    s.kind = DongleSelector::Kind::Index;
    s.index = index;
    return open(s);
}

std::unique_ptr<CrazyradioUsb> CrazyradioUsb::openSerial(const std::string& serial) {
    DongleSelector s;
    s.kind = DongleSelector::Kind::Serial;
    s.serial = upper(serial);
    return open(s);
}

std::unique_ptr<CrazyradioUsb> CrazyradioUsb::open(const DongleSelector& selector) {
    const auto ctx = UsbContext::shared();
    auto radios = listRadios(ctx->get());
    struct Unref {
        decltype(radios)& r;
        ~Unref() {
            for (auto& [dev, d] : r) {
                libusb_unref_device(dev);
            }
        }
    } unref{radios};
    if (radios.empty()) {
        throw CrazyradioError(CrazyradioError::Kind::NoDongle, noDongleMessage());
    }
    if (selector.kind == DongleSelector::Kind::Index && selector.index >= radios.size()) {
        throw CrazyradioError(CrazyradioError::Kind::NotFound,
                              "no Crazyradio with index " + std::to_string(selector.index) + ": " +
                                  std::to_string(radios.size()) + " found");
    }
    std::string errors;
    int first_rc = 0;
    for (unsigned i = 0; i < radios.size(); ++i) {
        if (selector.kind == DongleSelector::Kind::Index && i != selector.index) {
            continue;
        }
        auto [dev, desc] = radios[i];
        CrazyradioDeviceInfo info = describe(dev, desc, i);
        libusb_device_handle* h = nullptr;
        int rc = libusb_open(dev, &h);
        if (rc == 0) {
            info.accessible = true;
            info.serial = upper(stringDescriptor(h, desc.iSerialNumber));
            info.product = stringDescriptor(h, desc.iProduct);
            info.model = modelOf(desc.bcdDevice, info.product);
            if (selector.kind == DongleSelector::Kind::Serial && info.serial != selector.serial) {
                libusb_close(h);
                continue;
            }
            int config = 0;
            if (libusb_get_configuration(h, &config) != 0 || config != 1) {
                libusb_set_configuration(h, 1);  // cflib does set_configuration(1)
            }
            rc = libusb_claim_interface(h, 0);
            if (rc == 0) {
                auto dongle =
                    std::unique_ptr<CrazyradioUsb>(new CrazyradioUsb(ctx, h, std::move(info)));
                std::lock_guard lock(dongle->mutex_);
                const DongleError e = dongle->initialiseLocked();
                if (e != DongleError::None) {
                    throw CrazyradioError(CrazyradioError::Kind::Usb,
                                          "Crazyradio at USB " + dongle->device_.port_path +
                                              ": initial settings failed: " + toString(e));
                }
                return dongle;
            }
            libusb_close(h);
        }
        if (first_rc == 0) {
            first_rc = rc;
        }
        if (!errors.empty()) {
            errors += '\n';
        }
        errors += accessMessage(rc, info);
    }
    if (first_rc != 0) {
        throw CrazyradioError(kindOf(first_rc), errors);
    }
    throw CrazyradioError(CrazyradioError::Kind::NotFound,
                          "no Crazyradio with serial " + selector.serial + " among " +
                              std::to_string(radios.size()) + " found");
}

CrazyradioUsb::CrazyradioUsb(std::shared_ptr<UsbContext> ctx, libusb_device_handle* handle,
                             CrazyradioDeviceInfo device)
    : ctx_(std::move(ctx)), handle_(handle), device_(std::move(device)) {
    info_.model = device_.model;
    info_.name =
        device_.product.empty()
            ? (device_.model == DongleModel::Crazyradio2 ? "Crazyradio 2.0" : "Crazyradio PA")
            : device_.product;
    info_.serial = device_.serial;
    info_.firmware_bcd = device_.bcd_device;
    // Double broadcast: PA builds flagged 99.55 and the 2.0's legacy protocol (docs/crtp.md,
    // docs/protocol.md).
    info_.double_broadcast =
        device_.model == DongleModel::Crazyradio2 || device_.bcd_device >= 0x9955;
    info_.inline_settings = device_.model == DongleModel::Crazyradio2 && probeInlineMode();
}

CrazyradioUsb::~CrazyradioUsb() {
    if (handle_ != nullptr) {
        if (!gone_) {
            libusb_release_interface(handle_, 0);
        }
        libusb_close(handle_);
    }
}

bool CrazyradioUsb::probeInlineMode() {
    // Older 2.0 firmware stalls an unknown request; switch straight back to the legacy format.
    if (vendorOut(kSetInlineMode, 1, 0) != DongleError::None) {
        return false;
    }
    vendorOut(kSetInlineMode, 0, 0);
    return true;
}

DongleError CrazyradioUsb::mapError(int rc) {
    switch (rc) {
        case LIBUSB_SUCCESS:
            return DongleError::None;
        case LIBUSB_ERROR_NO_DEVICE:
            gone_ = true;
            return DongleError::Disconnected;
        case LIBUSB_ERROR_TIMEOUT:
            return DongleError::Timeout;
        default:
            return DongleError::Io;
    }
}

DongleError CrazyradioUsb::vendorOut(uint8_t request, uint16_t value, uint16_t index,
                                     std::span<const uint8_t> data) {
    if (gone_) {
        return DongleError::Disconnected;
    }
    std::array<unsigned char, 64> buf{};
    std::copy(data.begin(), data.end(), buf.begin());
    const int rc = libusb_control_transfer(handle_, kVendorOut, request, value, index, buf.data(),
                                           static_cast<uint16_t>(data.size()), kControlTimeout_ms);
    return rc < 0 ? mapError(rc) : DongleError::None;
}

DongleError CrazyradioUsb::radioSetting(uint8_t request, uint16_t value,
                                        std::span<const uint8_t> data) {
    const DongleError e = vendorOut(request, value, 0, data);
    inline_active_ = false;  // the 2.0 leaves inline mode on any of these
    return e;
}

DongleError CrazyradioUsb::doSetChannel(uint8_t channel) {
    return radioSetting(kSetRadioChannel, channel);
}
DongleError CrazyradioUsb::doSetDataRate(DataRate rate) {
    return radioSetting(kSetDataRate, static_cast<uint16_t>(rate));
}
DongleError CrazyradioUsb::doSetAddress(uint64_t address) {
    const auto bytes = addressBytes(address);
    return radioSetting(kSetRadioAddress, 0, bytes);
}
DongleError CrazyradioUsb::doSetPower(RadioPower power) {
    return vendorOut(kSetRadioPower, static_cast<uint16_t>(power), 0);
}
DongleError CrazyradioUsb::doSetArc(uint8_t arc) {
    const DongleError e = vendorOut(kSetRadioArc, arc, 0);
    if (e == DongleError::None) {
        arc_ = arc;
    }
    return e;
}
DongleError CrazyradioUsb::doSetArd(uint8_t ard) {
    return vendorOut(kSetRadioArd, ard, 0);
}
DongleError CrazyradioUsb::doSetAckEnable(bool enable) {
    const DongleError e = radioSetting(kAckEnable, enable ? 1 : 0);
    if (e == DongleError::None) {
        ack_enabled_ = enable;
    }
    return e;
}
DongleError CrazyradioUsb::doSetContinuousCarrier(bool on) {
    return vendorOut(kSetContCarrier, on ? 1 : 0, 0);
}

SendResult CrazyradioUsb::doSend(std::span<const uint8_t> bytes) {
    if (gone_) {
        return SendResult::failure(DongleError::Disconnected);
    }
    if (bytes.empty() || bytes.size() > 2 * kMaxAirPayload ||
        (bytes.size() > kMaxAirPayload && ack_enabled_)) {
        return SendResult::failure(DongleError::InvalidArgument);
    }
    std::array<unsigned char, 2 * kMaxAirPayload> out{};
    std::copy(bytes.begin(), bytes.end(), out.begin());
    int transferred = 0;
    int rc = libusb_bulk_transfer(handle_, kEndpointOut, out.data(), static_cast<int>(bytes.size()),
                                  &transferred, kBulkOutTimeout_ms);
    if (rc != 0) {
        return SendResult::failure(mapError(rc));
    }
    if (transferred != static_cast<int>(bytes.size())) {
        return SendResult::failure(DongleError::Io);
    }
    if (!ack_enabled_) {
        return SendResult::unacknowledged();  // no IN transfer in no-ack mode
    }
    std::array<unsigned char, 64> in{};
    rc = libusb_bulk_transfer(handle_, kEndpointIn, in.data(), static_cast<int>(in.size()),
                              &transferred, kBulkInTimeout_ms);
    if (rc != 0) {
        return SendResult::failure(mapError(rc));
    }
    SendResult r;
    if (transferred < 1) {
        return SendResult::failure(DongleError::Io);
    }
    r.status = in[0];
    r.acked = (in[0] & 0x01) != 0;
    if (r.acked) {
        r.power_detector = (in[0] & 0x02) != 0;
        r.retries = static_cast<uint8_t>(in[0] >> 4);
        const auto n =
            std::min<std::size_t>(static_cast<std::size_t>(transferred) - 1, kMaxAirPayload);
        std::copy_n(in.begin() + 1, n, r.ack.bytes.begin());
        r.ack.size = static_cast<uint8_t>(n);
    } else {
        r.retries = arc_;  // the PA reports 0 for a failed transfer
    }
    return r;
}

SendResult CrazyradioUsb::doSendInline(const RadioSettings& s, std::span<const uint8_t> bytes) {
    if (gone_) {
        return SendResult::failure(DongleError::Disconnected);
    }
    if (!inline_active_) {
        if (const DongleError e = vendorOut(kSetInlineMode, 1, 0); e != DongleError::None) {
            return SendResult::failure(e);
        }
        inline_active_ = true;
    }
    // OUT: [total length, rate | ack<<4, channel, address (5, as SET_RADIO_ADDRESS), payload].
    constexpr std::size_t kHeader = 8;
    std::array<unsigned char, kHeader + kMaxAirPayload> out{};
    out[0] = static_cast<unsigned char>(kHeader + bytes.size());
    out[1] =
        static_cast<unsigned char>(static_cast<uint8_t>(s.data_rate) | (s.ack_enable ? 0x10 : 0));
    out[2] = s.channel;
    const auto a = addressBytes(s.address);
    std::copy(a.begin(), a.end(), out.begin() + 3);
    std::copy(bytes.begin(), bytes.end(), out.begin() + kHeader);
    int transferred = 0;
    int rc = libusb_bulk_transfer(handle_, kEndpointOut, out.data(), out[0], &transferred,
                                  kBulkOutTimeout_ms);
    if (rc != 0) {
        return SendResult::failure(mapError(rc));
    }
    ack_enabled_ = s.ack_enable;
    // IN (always, even without ack): [total length, status, ack payload].
    std::array<unsigned char, 64> in{};
    rc = libusb_bulk_transfer(handle_, kEndpointIn, in.data(), static_cast<int>(in.size()),
                              &transferred, kBulkInTimeout_ms);
    if (rc != 0) {
        return SendResult::failure(mapError(rc));
    }
    if (transferred < 2) {
        return SendResult::failure(DongleError::Io);
    }
    if ((in[1] & 0x04) != 0) {
        return SendResult::failure(DongleError::Unsupported);  // "invalid settings"
    }
    if (!s.ack_enable) {
        return SendResult::unacknowledged();
    }
    SendResult r;
    r.status = in[1];
    r.acked = (in[1] & 0x01) != 0;
    r.power_detector = (in[1] & 0x02) != 0;
    r.retries = r.acked ? static_cast<uint8_t>(in[1] >> 4) : s.arc;
    if (r.acked) {
        const std::size_t total =
            std::min<std::size_t>(in[0], static_cast<std::size_t>(transferred));
        const std::size_t n = total > 2 ? std::min(total - 2, kMaxAirPayload) : 0;
        std::copy_n(in.begin() + 2, n, r.ack.bytes.begin());
        r.ack.size = static_cast<uint8_t>(n);
    }
    return r;
}

DongleInfo CrazyradioUsb::doInfo() const {
    return info_;
}

bool CrazyradioUsb::doPresent() const {
    return !gone_;
}

// ---- hotplug ----

namespace {

int LIBUSB_CALL hotplugCallback(libusb_context*, libusb_device* dev, libusb_hotplug_event event,
                                void* user) {
    auto* self = static_cast<CrazyradioHotplug*>(user);
    libusb_device_descriptor d{};
    libusb_get_device_descriptor(dev, &d);
    // Opening a device from inside the callback is not allowed, so no serial here.
    const CrazyradioDeviceInfo info = describe(dev, d, 0);
    self->dispatch(event == LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED ? CrazyradioHotplug::Event::Arrived
                                                                : CrazyradioHotplug::Event::Left,
                   info);
    return 0;
}

}  // namespace

bool CrazyradioHotplug::supported() {
    return libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG) != 0;
}

CrazyradioHotplug::CrazyradioHotplug(Callback callback, bool enumerate_existing)
    : ctx_(UsbContext::shared()), callback_(std::move(callback)) {
    if (!supported()) {
        throw CrazyradioError(CrazyradioError::Kind::Usb,
                              "libusb has no hotplug support on this platform; poll "
                              "CrazyradioUsb::enumerate() instead");
    }
    const int rc = libusb_hotplug_register_callback(
        ctx_->get(),
        static_cast<libusb_hotplug_event>(LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED |
                                          LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT),
        enumerate_existing ? LIBUSB_HOTPLUG_ENUMERATE : static_cast<libusb_hotplug_flag>(0),
        kCrazyradioVid, kCrazyradioPid, LIBUSB_HOTPLUG_MATCH_ANY, hotplugCallback, this, &handle_);
    if (rc != LIBUSB_SUCCESS) {
        throw CrazyradioError(
            CrazyradioError::Kind::Usb,
            std::string("libusb_hotplug_register_callback: ") + libusb_error_name(rc));
    }
    thread_ = std::thread([this] {
        while (running_) {
            timeval tv{0, 100'000};
            libusb_handle_events_timeout_completed(ctx_->get(), &tv, nullptr);
        }
    });
}

CrazyradioHotplug::~CrazyradioHotplug() {
    // Deregistering wakes the event thread, which then sees running_ == false.
    running_ = false;
    libusb_hotplug_deregister_callback(ctx_->get(), handle_);
    if (thread_.joinable()) {
        thread_.join();
    }
}

void CrazyradioHotplug::dispatch(Event e, const CrazyradioDeviceInfo& info) {
    if (callback_) {
        callback_(e, info);
    }
}

}  // namespace ns::radio
