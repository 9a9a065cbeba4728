#include "app/station/gamepad/gamepad_input.hpp"

#include <SDL2/SDL.h>

#include <algorithm>
#include <cassert>

#include "app/station/gamepad/action_mapping.hpp"

namespace ns::station {

static_assert(kGamepadAxisCount == SDL_CONTROLLER_AXIS_MAX);
static_assert(kGamepadButtonCount == SDL_CONTROLLER_BUTTON_MAX);
static_assert(static_cast<int>(GamepadButton::DpadRight) == SDL_CONTROLLER_BUTTON_DPAD_RIGHT);
static_assert(static_cast<int>(GamepadAxis::TriggerRight) == SDL_CONTROLLER_AXIS_TRIGGERRIGHT);

namespace {

constexpr Uint32 kSubsystems = SDL_INIT_GAMECONTROLLER | SDL_INIT_JOYSTICK;

std::string guidString(SDL_JoystickGUID guid) {
    char buf[33] = {};
    SDL_JoystickGetGUIDString(guid, buf, sizeof buf);
    return buf;
}

}  // namespace

GamepadInput::GamepadInput() : GamepadInput(Config{}) {}

GamepadInput::GamepadInput(Config config) : config_(std::move(config)) {}

GamepadInput::~GamepadInput() {
    close();
}

std::string GamepadInput::defaultUserMappingsPath() {
    return gamepadConfigDir() + "/gamecontrollerdb.txt";
}

bool GamepadInput::open(std::string* error) {
    if (open_) {
        return true;
    }
    // The station's own handlers (Qt) own SIGINT/SIGTERM; SDL must not turn them into SDL_QUIT.
    SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
    // No SDL window exists, so SDL would otherwise think it is never focused.
    SDL_SetHint(SDL_HINT_JOYSTICK_ALLOW_BACKGROUND_EVENTS, "1");
    if (SDL_InitSubSystem(kSubsystems) != 0) {
        if (error != nullptr) {
            *error = std::string("SDL game controller init failed: ") + SDL_GetError();
        }
        return false;
    }
    open_ = true;
    thread_ = std::this_thread::get_id();
    if (!config_.user_mappings_path.empty()) {
        SDL_RWops* rw = SDL_RWFromFile(config_.user_mappings_path.c_str(), "rb");
        if (rw != nullptr) {  // no file is the usual case, not an error
            const int n = SDL_GameControllerAddMappingsFromRW(rw, 1);
            user_mappings_loaded_ = std::max(n, 0);
        }
    }
    reconcile(pending_);
    return true;
}

void GamepadInput::close() {
    if (!open_) {
        return;
    }
    for (Device& d : controllers_) {
        SDL_GameControllerClose(d.controller);
    }
    controllers_.clear();
    unmapped_.clear();
    pending_.clear();
    active_.reset();
    SDL_QuitSubSystem(kSubsystems);
    open_ = false;
}

GamepadInput::Device* GamepadInput::find(int32_t id) {
    for (Device& d : controllers_) {
        if (d.state.instance_id == id) {
            return &d;
        }
    }
    return nullptr;
}

const GamepadInput::Device* GamepadInput::find(int32_t id) const {
    return const_cast<GamepadInput*>(this)->find(id);
}

void GamepadInput::reconcile(std::vector<GamepadEvent>& events) {
    // Device indices shift on every plug event; instance ids do not, so match by those.
    const int n = SDL_NumJoysticks();
    for (int i = 0; i < n; ++i) {
        const SDL_JoystickID id = SDL_JoystickGetDeviceInstanceID(i);
        if (id < 0 || find(id) != nullptr) {
            continue;
        }
        const std::string guid = guidString(SDL_JoystickGetDeviceGUID(i));
        const auto um =
            std::find_if(unmapped_.begin(), unmapped_.end(),
                         [&](const GamepadDeviceInfo& u) { return u.instance_id == id; });
        if (SDL_IsGameController(i)) {
            SDL_GameController* gc = SDL_GameControllerOpen(i);
            if (gc == nullptr) {
                continue;  // vanished between the count and the open; its removal event follows
            }
            if (um != unmapped_.end()) {
                unmapped_.erase(um);
            }
            Device d;
            d.controller = gc;
            d.state.connected = true;
            d.state.instance_id = id;
            const char* name = SDL_GameControllerName(gc);
            d.state.name = name != nullptr ? name : "gamepad";
            d.state.guid = guid;
            controllers_.push_back(d);
            refreshState(controllers_.back());
            events.push_back({GamepadEvent::Kind::Added, id, d.state.name, guid});
        } else if (um == unmapped_.end()) {
            GamepadDeviceInfo info;
            info.instance_id = id;
            const char* name = SDL_JoystickNameForIndex(i);
            info.name = name != nullptr ? name : "joystick";
            info.guid = guid;
            info.mapped = false;
            if (SDL_Joystick* js = SDL_JoystickOpen(i)) {
                info.joystick_axes = SDL_JoystickNumAxes(js);
                info.joystick_buttons = SDL_JoystickNumButtons(js);
                SDL_JoystickClose(js);
            }
            unmapped_.push_back(info);
            events.push_back({GamepadEvent::Kind::UnmappedAdded, id, info.name, guid});
        }
    }
    pickActive();
}

void GamepadInput::removeController(int32_t id, std::vector<GamepadEvent>& events) {
    const auto it = std::find_if(controllers_.begin(), controllers_.end(),
                                 [&](const Device& d) { return d.state.instance_id == id; });
    if (it == controllers_.end()) {
        return;
    }
    events.push_back({GamepadEvent::Kind::Removed, id, it->state.name, it->state.guid});
    SDL_GameControllerClose(it->controller);
    controllers_.erase(it);
    if (active_ == id) {
        active_.reset();
    }
}

void GamepadInput::pickActive() {
    if (!active_ && config_.auto_select && !controllers_.empty()) {
        active_ = controllers_.front().state.instance_id;
    }
}

void GamepadInput::refreshState(Device& d) {
    GamepadState& s = d.state;
    for (int a = 0; a < kGamepadAxisCount; ++a) {
        s.axes[a] = normaliseAxis(
            SDL_GameControllerGetAxis(d.controller, static_cast<SDL_GameControllerAxis>(a)));
    }
    for (int b = 0; b < kGamepadButtonCount; ++b) {
        s.buttons[b] = SDL_GameControllerGetButton(d.controller,
                                                   static_cast<SDL_GameControllerButton>(b)) != 0;
    }
    s.sequence = sequence_;
}

std::vector<GamepadEvent> GamepadInput::poll() {
    std::vector<GamepadEvent> events = std::move(pending_);
    pending_.clear();
    if (!open_) {
        return events;
    }
    assert(std::this_thread::get_id() == thread_ && "GamepadInput: poll on the open() thread");
    ++sequence_;
    for (Device& d : controllers_) {
        d.state.presses.fill(0);
    }
    SDL_PumpEvents();
    bool plugged = false;
    SDL_Event e;
    // Only joystick and controller events: the queue is process-wide.
    while (SDL_PeepEvents(&e, 1, SDL_GETEVENT, SDL_JOYAXISMOTION, SDL_CONTROLLERSENSORUPDATE) > 0) {
        switch (e.type) {
            case SDL_CONTROLLERDEVICEADDED:
            case SDL_JOYDEVICEADDED:
                plugged = true;  // `which` is a device index here; reconcile() sorts it out
                break;
            case SDL_CONTROLLERDEVICEREMOVED:
                removeController(e.cdevice.which, events);
                break;
            case SDL_JOYDEVICEREMOVED: {
                removeController(e.jdevice.which, events);
                const auto um = std::find_if(
                    unmapped_.begin(), unmapped_.end(),
                    [&](const GamepadDeviceInfo& u) { return u.instance_id == e.jdevice.which; });
                if (um != unmapped_.end()) {
                    events.push_back(
                        {GamepadEvent::Kind::UnmappedRemoved, um->instance_id, um->name, um->guid});
                    unmapped_.erase(um);
                }
                break;
            }
            case SDL_CONTROLLERDEVICEREMAPPED:
                if (Device* d = find(e.cdevice.which)) {
                    const char* name = SDL_GameControllerName(d->controller);
                    d->state.name = name != nullptr ? name : d->state.name;
                    events.push_back({GamepadEvent::Kind::Remapped, d->state.instance_id,
                                      d->state.name, d->state.guid});
                }
                break;
            case SDL_CONTROLLERBUTTONDOWN:
                if (Device* d = find(e.cbutton.which)) {
                    if (e.cbutton.button < kGamepadButtonCount) {
                        uint8_t& n = d->state.presses[e.cbutton.button];
                        n = static_cast<uint8_t>(n < 255 ? n + 1 : n);
                    }
                }
                break;
            default:
                break;
        }
    }
    // A controller can go without a removal event reaching us (e.g. closed underneath).
    for (std::size_t i = controllers_.size(); i-- > 0;) {
        if (!SDL_GameControllerGetAttached(controllers_[i].controller)) {
            removeController(controllers_[i].state.instance_id, events);
        }
    }
    if (plugged) {
        reconcile(events);
    }
    pickActive();
    for (Device& d : controllers_) {
        refreshState(d);
    }
    return events;
}

std::vector<GamepadDeviceInfo> GamepadInput::devices() const {
    std::vector<GamepadDeviceInfo> out;
    for (const Device& d : controllers_) {
        GamepadDeviceInfo info;
        info.instance_id = d.state.instance_id;
        info.name = d.state.name;
        info.guid = d.state.guid;
        info.mapped = true;
        SDL_Joystick* js = SDL_GameControllerGetJoystick(d.controller);
        info.joystick_axes = SDL_JoystickNumAxes(js);
        info.joystick_buttons = SDL_JoystickNumButtons(js);
        out.push_back(info);
    }
    out.insert(out.end(), unmapped_.begin(), unmapped_.end());
    return out;
}

bool GamepadInput::setActiveDevice(int32_t id) {
    if (find(id) == nullptr) {
        return false;
    }
    active_ = id;
    return true;
}

GamepadState GamepadInput::activeState() const {
    return active_ ? state(*active_) : GamepadState{};
}

GamepadState GamepadInput::state(int32_t id) const {
    if (const Device* d = find(id)) {
        return d->state;
    }
    GamepadState s;
    s.sequence = sequence_;
    return s;
}

int GamepadInput::addMapping(const std::string& line, std::string* error) {
    if (!open_) {
        if (error != nullptr) {
            *error = "gamepad input is not open";
        }
        return -1;
    }
    const int r = SDL_GameControllerAddMapping(line.c_str());
    if (r < 0) {
        if (error != nullptr) {
            *error = std::string("invalid mapping: ") + SDL_GetError();
        }
        return r;
    }
    // SDL tells opened controllers (REMAPPED) but not joysticks the new line makes usable.
    reconcile(pending_);
    return r;
}

int GamepadInput::loadMappingsFile(const std::string& path, std::string* error) {
    if (!open_) {
        if (error != nullptr) {
            *error = "gamepad input is not open";
        }
        return -1;
    }
    const int n = SDL_GameControllerAddMappingsFromFile(path.c_str());
    if (n < 0) {
        if (error != nullptr) {
            *error = path + ": " + SDL_GetError();
        }
        return n;
    }
    reconcile(pending_);
    return n;
}

std::string GamepadInput::mappingFor(int32_t id) const {
    const Device* d = find(id);
    if (d == nullptr) {
        return {};
    }
    char* m = SDL_GameControllerMapping(d->controller);
    if (m == nullptr) {
        return {};
    }
    std::string out = m;
    SDL_free(m);
    return out;
}

}  // namespace ns::station
