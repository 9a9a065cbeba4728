#pragma once
// SDL virtual joysticks for headless gamepad tests (no hardware, no display).
#include <SDL2/SDL.h>

#include <cstdlib>
#include <string>

#include "app/station/gamepad/gamepad_types.hpp"

namespace ns::station::test {

// Keeps SDL's joystick subsystem alive for the test so virtual devices can exist before and
// after a GamepadInput (which inits/quits the game-controller subsystem itself).
class SdlJoystickScope {
public:
    SdlJoystickScope() {
        setenv("SDL_VIDEODRIVER", "dummy", 0);
        SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
        ok_ = SDL_InitSubSystem(SDL_INIT_JOYSTICK) == 0;
    }
    ~SdlJoystickScope() {
        if (ok_) {
            SDL_QuitSubSystem(SDL_INIT_JOYSTICK);
        }
    }
    bool ok() const { return ok_; }

private:
    bool ok_ = false;
};

class VirtualPad {
public:
    // A full SDL GameController (every axis and button; SDL maps it automatically).
    bool attachController(const char* name = "Virtual Pad") {
        SDL_VirtualJoystickDesc d{};
        d.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
        d.type = SDL_JOYSTICK_TYPE_GAMECONTROLLER;
        d.naxes = SDL_CONTROLLER_AXIS_MAX;
        d.nbuttons = SDL_CONTROLLER_BUTTON_MAX;
        d.name = name;
        return attach(d);
    }
    // A plain joystick SDL has no mapping for (until a test gives it one).
    bool attachUnknown(const char* name, uint16_t vendor, uint16_t product, int axes = 4,
                       int buttons = 8) {
        SDL_VirtualJoystickDesc d{};
        d.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
        d.type = SDL_JOYSTICK_TYPE_UNKNOWN;
        d.naxes = static_cast<Uint16>(axes);
        d.nbuttons = static_cast<Uint16>(buttons);
        d.vendor_id = vendor;
        d.product_id = product;
        d.name = name;
        return attach(d);
    }

    ~VirtualPad() { detach(); }

    bool attached() const { return js_ != nullptr; }
    SDL_JoystickID instanceId() const { return js_ != nullptr ? SDL_JoystickInstanceID(js_) : -1; }
    std::string guid() const {
        char buf[33] = {};
        SDL_JoystickGetGUIDString(SDL_JoystickGetGUID(js_), buf, sizeof buf);
        return buf;
    }

    // Raw joystick axis/button numbers (for unknown pads, these are what a mapping names).
    void setRawAxis(int axis, float v) {
        SDL_JoystickSetVirtualAxis(js_, axis,
                                   static_cast<Sint16>(v >= 0.0f ? v * 32767.0f : v * 32768.0f));
    }
    void setRawButton(int button, bool down) {
        SDL_JoystickSetVirtualButton(js_, button, down ? 1 : 0);
    }
    // For the automatic mapping, joystick axis/button n is controller axis/button n.
    void setAxis(GamepadAxis a, float v) { setRawAxis(static_cast<int>(a), v); }
    void setButton(GamepadButton b, bool down) { setRawButton(static_cast<int>(b), down); }
    void centre() {
        for (int a = 0; a < 4; ++a) {
            setRawAxis(a, 0.0f);
        }
    }

    void detach() {
        if (js_ == nullptr) {
            return;
        }
        const SDL_JoystickID id = SDL_JoystickInstanceID(js_);
        SDL_JoystickClose(js_);
        js_ = nullptr;
        // Device indices shift with every plug event; find ours by instance id.
        for (int i = 0; i < SDL_NumJoysticks(); ++i) {
            if (SDL_JoystickGetDeviceInstanceID(i) == id) {
                SDL_JoystickDetachVirtual(i);
                break;
            }
        }
    }

private:
    bool attach(const SDL_VirtualJoystickDesc& d) {
        const int index = SDL_JoystickAttachVirtualEx(&d);
        if (index < 0) {
            return false;
        }
        js_ = SDL_JoystickOpen(index);
        return js_ != nullptr;
    }

    SDL_Joystick* js_ = nullptr;
};

}  // namespace ns::station::test
