#pragma once
// Gamepads through SDL2's GameController API: SDL's built-in mapping database, the user's
// mappings, hot-plug, and a pollable state snapshot per device.
//
// Mapping precedence (SDL's own priorities): built-in database < the user's
// <config dir>/gamecontrollerdb.txt (loaded at open()) and addMapping() < SDL_GAMECONTROLLERCONFIG
// / SDL_GAMECONTROLLERCONFIG_FILE from the environment, which SDL reads itself at init.
//
// Threading: not thread-safe. open(), poll() and every other call run on ONE thread — the one
// that pumps SDL's events (SDL wants joystick pumping on a single thread). The station calls
// poll() from a 100 Hz timer on its engine thread, then ManualFlightController::tick() with
// activeState() on the same thread. Constructing on another thread is fine; open() is what
// initialises SDL.
#include <cstdint>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/station/gamepad/gamepad_types.hpp"

struct _SDL_GameController;

namespace ns::station {

struct GamepadDeviceInfo {
    int32_t instance_id = -1;
    std::string name;
    std::string guid;
    // False: SDL sees a joystick but has no GameController mapping for its GUID; a line for
    // that GUID in gamecontrollerdb.txt (or addMapping()) makes it usable.
    bool mapped = false;
    int joystick_axes = 0;
    int joystick_buttons = 0;
};

struct GamepadEvent {
    enum class Kind : uint8_t { Added, Removed, Remapped, UnmappedAdded, UnmappedRemoved };
    Kind kind = Kind::Added;
    int32_t instance_id = -1;
    std::string name;
    std::string guid;
};

class GamepadInput {
public:
    struct Config {
        std::string user_mappings_path = defaultUserMappingsPath();  // missing file is fine
        bool auto_select = true;  // the first controller becomes active whenever none is
    };

    GamepadInput();
    explicit GamepadInput(Config config);
    ~GamepadInput();
    GamepadInput(const GamepadInput&) = delete;
    GamepadInput& operator=(const GamepadInput&) = delete;

    // Initialises SDL's game-controller subsystem (reference counted) and loads the user's
    // mappings file. False with a message if SDL cannot start.
    bool open(std::string* error = nullptr);
    bool isOpen() const { return open_; }
    void close();

    // Pumps SDL, handles hot-plug, refreshes every device's state. Returns what changed since
    // the previous poll (including devices found by open() or a new mapping).
    std::vector<GamepadEvent> poll();

    // Mapped controllers first, then joysticks without a mapping.
    std::vector<GamepadDeviceInfo> devices() const;
    std::optional<int32_t> activeDevice() const { return active_; }
    bool setActiveDevice(int32_t instance_id);  // false if no such mapped controller
    GamepadState activeState() const;           // connected = false when none
    GamepadState state(int32_t instance_id) const;

    // SDL_GameControllerAddMapping: 1 added, 0 updated, −1 invalid (error says why). A joystick
    // the new line describes opens as a controller at once.
    int addMapping(const std::string& mapping_line, std::string* error = nullptr);
    // Lines added from a gamecontrollerdb-style file, −1 if it cannot be read.
    int loadMappingsFile(const std::string& path, std::string* error = nullptr);
    int userMappingsLoaded() const { return user_mappings_loaded_; }
    std::string mappingFor(int32_t instance_id) const;  // SDL's mapping line, empty if none

    // <config dir>/gamecontrollerdb.txt ($XDG_CONFIG_HOME/nanoswarm or ~/.config/nanoswarm).
    static std::string defaultUserMappingsPath();

private:
    struct Device {
        _SDL_GameController* controller = nullptr;
        GamepadState state;
    };

    void reconcile(std::vector<GamepadEvent>& events);
    void removeController(int32_t instance_id, std::vector<GamepadEvent>& events);
    void refreshState(Device& d);
    void pickActive();
    Device* find(int32_t instance_id);
    const Device* find(int32_t instance_id) const;

    Config config_;
    bool open_ = false;
    std::thread::id thread_;
    std::vector<Device> controllers_;
    std::vector<GamepadDeviceInfo> unmapped_;
    std::optional<int32_t> active_;
    std::vector<GamepadEvent> pending_;  // found outside poll() (open, addMapping), reported by it
    int user_mappings_loaded_ = 0;
    uint64_t sequence_ = 0;
};

}  // namespace ns::station
