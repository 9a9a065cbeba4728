#include "radio/swarm_scheduler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/crtp/setpoint_generic.hpp"
#include "core/crtp/supervisor.hpp"
#include "radio/emulated_dongle.hpp"

namespace ns::radio {
namespace {

constexpr uint32_t kSetpointKey = 0x5E7901u;
using Nanos = std::chrono::nanoseconds;
constexpr Nanos kNever{std::numeric_limits<Nanos::rep>::max()};

// Every pose of the frame into packets: packed poses two per packet, packed positions four.
template <class Item, std::size_t N, class Encode>
void packInto(std::vector<std::pair<Item, std::size_t>>& items, Encode encode,
              std::vector<std::pair<AirPacket, std::vector<std::size_t>>>& out) {
    for (std::size_t i = 0; i < items.size(); i += N) {
        std::array<Item, N> chunk{};
        std::vector<std::size_t> who;
        const std::size_t n = std::min(N, items.size() - i);
        for (std::size_t k = 0; k < n; ++k) {
            chunk[k] = items[i + k].first;
            who.push_back(items[i + k].second);
        }
        if (const auto p = encode(std::span<const Item>(chunk.data(), n))) {
            out.emplace_back(AirPacket::fromCrtp(*p), std::move(who));
        }
    }
}

// Packed setpoints carry yaw 0 and no yaw rate: anything else must stay a unicast.
constexpr float kPackYawTolerance_rad = 0.5f * 3.14159265f / 180.0f;
constexpr float kPackYawRateTolerance_rad_s = 0.01f;

std::optional<ns::crtp::PackedSetpoint> packable(const ns::crtp::Packet& p, uint8_t id) {
    ns::crtp::PackedSetpoint s;
    s.id = id;
    if (const auto fs = ns::crtp::decodeFullState(p)) {
        const auto& q = fs->attitude;
        const float yaw =
            std::atan2(2.0f * (q.w * q.z + q.x * q.y), 1.0f - 2.0f * (q.y * q.y + q.z * q.z));
        if (std::fabs(yaw) > kPackYawTolerance_rad ||
            std::fabs(fs->rate_rad_s[2]) > kPackYawRateTolerance_rad_s) {
            return std::nullopt;
        }
        s.position_m = fs->position_m;
        s.velocity_m_s = fs->velocity_m_s;
    } else if (const auto ps = ns::crtp::decodePositionSetpoint(p)) {
        if (std::fabs(ps->yaw_deg) > 0.5f) {
            return std::nullopt;
        }
        s.position_m = {ps->x_m, ps->y_m, ps->z_m};
    } else {
        return std::nullopt;
    }
    if (!ns::crtp::packedSetpointFits(s)) {
        return std::nullopt;
    }
    return s;
}

}  // namespace

SwarmScheduler::SwarmScheduler(Dongle& dongle, SwarmSchedulerConfig config)
    : dongle_(dongle), config_(config) {}

SwarmScheduler::~SwarmScheduler() = default;

SwarmScheduler::VehicleId SwarmScheduler::addVehicle(LinkConfig config,
                                                     std::optional<uint8_t> mocap_id) {
    if (!config.radio.ack_enable) {
        throw std::invalid_argument("swarm scheduler: " + config.uri +
                                    " is a broadcast link; vehicles need acked links");
    }
    config.autoping = true;  // the scheduler decides when to poll
    config.lost_after_failures = config_.lost_after_failures;
    config.lost_after_silence = config_.lost_after_silence;
    std::lock_guard lock(mutex_);
    if (broadcast_settings_) {
        if (config.radio.channel != broadcast_settings_->channel ||
            config.radio.data_rate != broadcast_settings_->data_rate) {
            throw std::invalid_argument("swarm scheduler: " + config.uri + " is not on channel " +
                                        std::to_string(broadcast_settings_->channel) + "/" +
                                        std::string(toString(broadcast_settings_->data_rate)) +
                                        " served by this dongle");
        }
        // One ARC/ARD/power for everybody keeps unicast<->broadcast switches to address + ack.
        config.radio.arc = broadcast_settings_->arc;
        config.radio.ard = broadcast_settings_->ard;
        config.radio.power = broadcast_settings_->power;
    } else {
        RadioSettings b = config.radio;
        b.address = kBroadcastAddress;
        b.ack_enable = false;
        broadcast_settings_ = b;
    }
    auto v = std::make_unique<ScheduledVehicle>();
    v->mocap_id = mocap_id.value_or(ns::crtp::packedIdFromAddress(config.radio.address));
    v->link = std::make_unique<Link>(dongle_, std::move(config));
    const VehicleId id = vehicles_.size();
    v->link->setStateHandler([this, id](LinkState s, const std::string& reason) {
        StateHandler h;
        {
            std::lock_guard l(mutex_);
            h = on_state_;
        }
        if (h) {
            h(id, s, reason);
        }
    });
    vehicles_.push_back(std::move(v));
    return id;
}

SwarmScheduler::VehicleId SwarmScheduler::addVehicle(std::string_view uri,
                                                     std::optional<uint8_t> mocap_id) {
    return addVehicle(LinkConfig::fromUri(parseUri(uri)), mocap_id);
}

std::size_t SwarmScheduler::vehicleCount() const {
    std::lock_guard lock(mutex_);
    return vehicles_.size();
}

std::optional<RadioSettings> SwarmScheduler::radioSettings() const {
    std::lock_guard lock(mutex_);
    if (vehicles_.empty()) {
        return std::nullopt;
    }
    return vehicles_.front()->link->config().radio;
}

std::optional<SwarmScheduler::VehicleId> SwarmScheduler::findByMocapId(uint8_t id) const {
    std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
        if (vehicles_[i]->mocap_id == id) {
            return i;
        }
    }
    return std::nullopt;
}

uint8_t SwarmScheduler::mocapId(VehicleId v) const {
    std::lock_guard lock(mutex_);
    return vehicles_.at(v)->mocap_id;
}

Link& SwarmScheduler::link(VehicleId v) {
    std::lock_guard lock(mutex_);
    return *vehicles_.at(v)->link;
}

void SwarmScheduler::wake() {
    {
        std::lock_guard lock(wake_mutex_);
        woken_ = true;
    }
    wake_cv_.notify_all();
}

void SwarmScheduler::submitPoses(std::span<const MocapPose> frame) {
    {
        std::lock_guard lock(mutex_);
        ++stats_.pose_frames;
        stats_.pose_packets_superseded += poses_.size();
        poses_.clear();
        if (dongle_gone_ || vehicles_.empty()) {
            return;
        }
        std::vector<std::pair<ns::crtp::PackedPose, std::size_t>> with_q;
        std::vector<std::pair<ns::crtp::PackedPosition, std::size_t>> without_q;
        constexpr std::size_t kNobody = std::numeric_limits<std::size_t>::max();
        for (const MocapPose& m : frame) {
            std::size_t who = kNobody;
            for (std::size_t i = 0; i < vehicles_.size(); ++i) {
                if (vehicles_[i]->mocap_id == m.id) {
                    who = i;
                    break;
                }
            }
            if (who == kNobody && !config_.forward_all_poses) {
                continue;
            }
            if (m.has_orientation && ns::crtp::quatUsable(m.q)) {
                with_q.emplace_back(ns::crtp::PackedPose{m.id, m.x_m, m.y_m, m.z_m, m.q}, who);
            } else {
                without_q.emplace_back(ns::crtp::PackedPosition{m.id, m.x_m, m.y_m, m.z_m}, who);
            }
        }
        // Start each frame at a different body, so that if frames come faster than they can be
        // sent the same vehicles are not always the ones left out.
        if (!with_q.empty()) {
            std::rotate(
                with_q.begin(),
                with_q.begin() + static_cast<std::ptrdiff_t>(
                                     (frame_counter_ * ns::crtp::kMaxPackedPoses) % with_q.size()),
                with_q.end());
        }
        ++frame_counter_;
        std::vector<std::pair<AirPacket, std::vector<std::size_t>>> packets;
        packInto<ns::crtp::PackedPose, ns::crtp::kMaxPackedPoses>(
            with_q, [](auto s) { return ns::crtp::encodePackedPoses(s); }, packets);
        packInto<ns::crtp::PackedPosition, ns::crtp::kMaxPackedPositions>(
            without_q, [](auto s) { return ns::crtp::encodePackedPositions(s); }, packets);
        for (auto& [air, who] : packets) {
            PosePacket p;
            p.air = air;
            for (std::size_t w : who) {
                if (w != kNobody) {
                    p.vehicles.push_back(w);
                }
            }
            poses_.push_back(std::move(p));
        }
    }
    wake();
}

bool SwarmScheduler::submitSetpoint(VehicleId v, const ns::crtp::Packet& setpoint) {
    if (!setpoint.sizeValid()) {
        return false;
    }
    const Nanos now = dongle_.now();  // not under mutex_: the dongle's lock is held on air
    {
        std::lock_guard lock(mutex_);
        ScheduledVehicle& veh = *vehicles_.at(v);
        ++veh.stats.setpoints_submitted;
        if (veh.setpoint) {
            ++veh.stats.setpoints_superseded;
        }
        if (veh.packed) {
            ++veh.stats.setpoints_superseded;
        }
        veh.packed.reset();
        veh.setpoint.reset();
        if (config_.pack_setpoints) {
            veh.packed = packable(setpoint, veh.mocap_id);
        }
        veh.setpoint_at = now;
        if (!veh.packed) {
            // Held here, not in the link's queue, so that a request slot for this vehicle really
            // sends the request instead of the (higher-priority) setpoint.
            veh.setpoint = setpoint;
        }
    }
    wake();
    return true;
}

bool SwarmScheduler::sendRequest(VehicleId v, const ns::crtp::Packet& packet, Priority priority) {
    Link* l;
    {
        std::lock_guard lock(mutex_);
        l = vehicles_.at(v)->link.get();
    }
    const bool ok = l->send(packet, priority);
    wake();
    return ok;
}

bool SwarmScheduler::queueBroadcastLocked(std::deque<BroadcastCopy>& q, const ns::crtp::Packet& p,
                                          unsigned repeats) {
    if (!p.sizeValid() || repeats == 0 || q.size() >= 256) {
        return false;
    }
    q.push_back(BroadcastCopy{AirPacket::fromCrtp(p), repeats});
    return true;
}

bool SwarmScheduler::broadcast(const ns::crtp::Packet& packet, unsigned repeats) {
    bool ok;
    {
        std::lock_guard lock(mutex_);
        ok = queueBroadcastLocked(commands_, packet,
                                  repeats == 0 ? config_.command_repeats : repeats);
    }
    wake();
    return ok;
}

bool SwarmScheduler::takeoffAll(float height_m, float duration_s, uint8_t group_mask) {
    ns::crtp::HlTakeoffLand2 m;
    m.group_mask = group_mask;
    m.height_m = height_m;
    m.use_current_yaw = true;
    m.duration_s = duration_s;
    return broadcast(ns::crtp::encodeHlTakeoff2(m));
}

bool SwarmScheduler::landAll(float height_m, float duration_s, uint8_t group_mask) {
    ns::crtp::HlTakeoffLand2 m;
    m.group_mask = group_mask;
    m.height_m = height_m;
    m.use_current_yaw = true;
    m.duration_s = duration_s;
    return broadcast(ns::crtp::encodeHlLand2(m));
}

bool SwarmScheduler::stopAll(uint8_t group_mask) {
    return broadcast(ns::crtp::encodeHlStop(ns::crtp::HlGroupMask{group_mask}));
}

bool SwarmScheduler::goToAll(const ns::crtp::HlGoTo& go_to) {
    return broadcast(ns::crtp::encodeHlGoTo2(go_to));
}

bool SwarmScheduler::startTrajectoryAll(const ns::crtp::HlStartTrajectory& start) {
    return broadcast(ns::crtp::encodeHlStartTrajectory2(start), 1);
}

void SwarmScheduler::emergencyStopAll() {
    std::vector<Link*> links;
    {
        std::lock_guard lock(mutex_);
        // Copies of the two kinds alternate (the queue is worked round-robin), so a burst of
        // interference cannot take out every copy of one kind.
        queueBroadcastLocked(emergency_, ns::crtp::encodeSupervisorEmergencyStop(),
                             config_.emergency_repeats);
        if (config_.legacy_emergency_stop) {
            queueBroadcastLocked(emergency_, ns::crtp::encodeLocEmergencyStop(),
                                 config_.emergency_repeats);
        }
        for (auto& v : vehicles_) {
            v->urgent = true;
            links.push_back(v->link.get());
        }
    }
    for (Link* l : links) {
        l->send(ns::crtp::encodeSupervisorEmergencyStop(), Priority::Emergency);
    }
    wake();
}

void SwarmScheduler::emergencyStop(VehicleId v) {
    Link* l;
    {
        std::lock_guard lock(mutex_);
        ScheduledVehicle& veh = *vehicles_.at(v);
        veh.urgent = true;
        veh.next_attempt = Nanos{0};  // an e-stop skips the backoff
        l = veh.link.get();
    }
    l->send(ns::crtp::encodeSupervisorEmergencyStop(), Priority::Emergency);
    wake();
}

void SwarmScheduler::reconnect(VehicleId v) {
    Link* l;
    {
        std::lock_guard lock(mutex_);
        ScheduledVehicle& veh = *vehicles_.at(v);
        veh.failures = 0;
        veh.backoff = Nanos{0};
        veh.next_attempt = Nanos{0};
        l = veh.link.get();
    }
    l->restartSession();
    wake();
}

std::optional<AirPacket> SwarmScheduler::packSetpointsLocked(std::vector<VehicleId>& who,
                                                             bool full_only) {
    const std::size_t n = vehicles_.size();
    std::vector<std::size_t> picked;
    for (std::size_t k = 0; k < n && picked.size() < ns::crtp::kMaxPackedSetpoints; ++k) {
        const std::size_t i = (packed_cursor_ + k) % n;
        if (vehicles_[i]->packed) {
            picked.push_back(i);
        }
    }
    if (picked.empty() || (full_only && picked.size() < ns::crtp::kMaxPackedSetpoints)) {
        return std::nullopt;
    }
    std::array<ns::crtp::PackedSetpoint, ns::crtp::kMaxPackedSetpoints> items{};
    for (std::size_t k = 0; k < picked.size(); ++k) {
        items[k] = *vehicles_[picked[k]]->packed;
    }
    const auto p = ns::crtp::encodePackedSetpoints(
        std::span<const ns::crtp::PackedSetpoint>(items.data(), picked.size()));
    packed_cursor_ = (picked.back() + 1) % n;
    for (std::size_t i : picked) {
        vehicles_[i]->packed.reset();
    }
    if (!p) {
        return std::nullopt;  // cannot happen for items that passed packable(); dropped
    }
    who.insert(who.end(), picked.begin(), picked.end());
    return AirPacket::fromCrtp(*p);
}

bool SwarmScheduler::eligibleLocked(const ScheduledVehicle& v, Nanos now) const {
    return now >= v.next_attempt;
}

std::optional<SwarmScheduler::VehicleId> SwarmScheduler::roundRobinLocked(
    std::size_t& cursor, Nanos now, const std::function<bool(const ScheduledVehicle&)>& want) {
    const std::size_t n = vehicles_.size();
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = (cursor + k) % n;
        const ScheduledVehicle& v = *vehicles_[i];
        if (eligibleLocked(v, now) && want(v)) {
            cursor = (i + 1) % n;
            return i;
        }
    }
    return std::nullopt;
}

SwarmScheduler::Action SwarmScheduler::unicastAction(VehicleId vehicle, Slot slot) {
    Action a;
    a.kind = Action::Kind::Unicast;
    a.vehicle = vehicle;
    a.slot = slot;
    return a;
}

AirPacket SwarmScheduler::takeRepeatedCopyLocked(std::deque<BroadcastCopy>& queue) {
    // Copies rotate to the back, so the repeats of several packets interleave instead of one
    // packet going out n times in a row.
    BroadcastCopy c = queue.front();
    queue.pop_front();
    if (--c.remaining > 0) {
        queue.push_back(c);
    }
    return c.air;
}

std::optional<SwarmScheduler::Action> SwarmScheduler::emergencyActionLocked() {
    if (emergency_.empty()) {
        return std::nullopt;
    }
    Action a;
    a.kind = Action::Kind::Emergency;
    a.first = takeRepeatedCopyLocked(emergency_);
    return a;
}

std::optional<SwarmScheduler::Action> SwarmScheduler::urgentActionLocked(Nanos now) {
    // Scanned from the first vehicle each time: every flagged vehicle (a unicast e-stop) goes
    // out before any other traffic, so the order among them does not matter.
    std::size_t urgent_cursor = 0;
    if (auto i = roundRobinLocked(urgent_cursor, now,
                                  [](const ScheduledVehicle& v) { return v.urgent; })) {
        return unicastAction(*i, Slot::Urgent);
    }
    return std::nullopt;
}

std::optional<SwarmScheduler::Action> SwarmScheduler::posesActionLocked() {
    if (poses_.empty()) {
        return std::nullopt;
    }
    Action a;
    a.kind = Action::Kind::Poses;
    PosePacket p = std::move(poses_.front());
    poses_.pop_front();
    a.first = p.air;
    a.pose_vehicles = std::move(p.vehicles);
    // Two equal-size packets share one USB transfer on dongles with double broadcast.
    if (!poses_.empty() && poses_.front().air.size == a.first.size &&
        a.first.size > kMaxAirPayload / 2) {
        a.second = poses_.front().air;
        a.pose_vehicles.insert(a.pose_vehicles.end(), poses_.front().vehicles.begin(),
                               poses_.front().vehicles.end());
        poses_.pop_front();
    }
    return a;
}

std::optional<SwarmScheduler::Action> SwarmScheduler::commandActionLocked(Nanos now,
                                                                          Nanos& next_due) {
    if (commands_.empty()) {
        return std::nullopt;
    }
    // Copies are spaced (repeat_spacing) so that one burst of interference cannot take them all.
    if (now < next_command_at_) {
        next_due = std::min(next_due, next_command_at_);
        return std::nullopt;
    }
    Action a;
    a.kind = Action::Kind::Command;
    a.first = takeRepeatedCopyLocked(commands_);
    next_command_at_ = now + config_.repeat_spacing;
    return a;
}

void SwarmScheduler::dropStaleSetpointsLocked(Nanos now) {
    for (auto& v : vehicles_) {
        if ((v->setpoint || v->packed) && now - v->setpoint_at > config_.setpoint_max_age) {
            v->setpoint.reset();
            v->packed.reset();
            ++v->stats.setpoints_stale;
        }
    }
}

std::optional<SwarmScheduler::Action> SwarmScheduler::packedSetpointsActionLocked() {
    std::vector<VehicleId> who;
    auto air = packSetpointsLocked(who);
    if (!air) {
        return std::nullopt;
    }
    Action a;
    a.kind = Action::Kind::PackedSetpoints;
    a.first = *air;
    // Where the dongle pairs equal-size broadcasts a second full packet rides along
    // (packSetpointsLocked only takes a full second packet).
    if (a.first.size == 1 + ns::crtp::kMaxPackedSetpoints * ns::crtp::kPackedSetpointItemBytes) {
        if (auto air2 = packSetpointsLocked(who, true)) {
            a.second = *air2;
        }
    }
    a.pose_vehicles = std::move(who);
    return a;
}

std::optional<SwarmScheduler::Action> SwarmScheduler::streamedUnicastActionLocked(Nanos now) {
    auto has_request = [](const ScheduledVehicle& v) { return v.link->hasPending(); };
    // Setpoints outrank requests, but a long run of setpoints yields one slot to a request so
    // that a parameter read cannot starve while the swarm flies.
    const bool share_due =
        config_.request_share_every != 0 && setpoint_run_ >= config_.request_share_every;
    if (share_due) {
        if (auto i = roundRobinLocked(request_cursor_, now, has_request)) {
            setpoint_run_ = 0;
            return unicastAction(*i, Slot::Request);
        }
    }
    if (auto i = roundRobinLocked(setpoint_cursor_, now, [](const ScheduledVehicle& v) {
            return v.setpoint.has_value();
        })) {
        ++setpoint_run_;
        return unicastAction(*i, Slot::Setpoint);
    }
    setpoint_run_ = 0;
    if (auto i = roundRobinLocked(request_cursor_, now, has_request)) {
        return unicastAction(*i, Slot::Request);
    }
    if (auto i = roundRobinLocked(drain_cursor_, now,
                                  [](const ScheduledVehicle& v) { return v.drain; })) {
        return unicastAction(*i, Slot::Drain);
    }
    return std::nullopt;
}

std::optional<SwarmScheduler::Action> SwarmScheduler::pollActionLocked(Nanos now, Nanos& next_due) {
    // The vehicle waiting longest first.
    std::optional<VehicleId> oldest;
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
        const ScheduledVehicle& v = *vehicles_[i];
        const Nanos due = std::max(v.last_transfer + config_.poll_interval, v.next_attempt);
        if (due > now) {
            next_due = std::min(next_due, due);
            continue;
        }
        if (!oldest || v.last_transfer < vehicles_[*oldest]->last_transfer) {
            oldest = i;
        }
    }
    if (oldest) {
        return unicastAction(*oldest, Slot::Poll);
    }
    return std::nullopt;
}

void SwarmScheduler::noteBackoffDueLocked(Nanos now, Nanos& next_due) const {
    // Vehicles in backoff with something to send wake the scheduler when their backoff ends.
    for (const auto& v : vehicles_) {
        if (!eligibleLocked(*v, now) && (v->setpoint || v->urgent || v->drain)) {
            next_due = std::min(next_due, v->next_attempt);
        }
    }
}

// The order of service in radio/swarm_scheduler.hpp, one step per line; the first step with
// something to do decides.
SwarmScheduler::Action SwarmScheduler::decideLocked(Nanos now, Nanos& next_due) {
    next_due = kNever;
    if (vehicles_.empty() || !broadcast_settings_) {
        return {};
    }
    if (auto a = emergencyActionLocked()) {
        return std::move(*a);
    }
    if (auto a = urgentActionLocked(now)) {
        return std::move(*a);
    }
    if (auto a = posesActionLocked()) {
        return std::move(*a);
    }
    if (auto a = commandActionLocked(now, next_due)) {
        return std::move(*a);
    }
    dropStaleSetpointsLocked(now);
    if (auto a = packedSetpointsActionLocked()) {
        return std::move(*a);
    }
    if (auto a = streamedUnicastActionLocked(now)) {
        return std::move(*a);
    }
    if (auto a = pollActionLocked(now, next_due)) {
        return std::move(*a);
    }
    noteBackoffDueLocked(now, next_due);
    return {};
}

SwarmScheduler::StepResult SwarmScheduler::step() {
    StepResult result;
    const Nanos now = dongle_.now();
    Action a;
    {
        std::lock_guard lock(mutex_);
        ++stats_.steps;
        if (dongle_gone_) {
            if (now < next_dongle_probe_) {
                ++stats_.idle_steps;
                result.next_due = next_dongle_probe_;
                return result;
            }
            next_dongle_probe_ = now + config_.dongle_retry_interval;
        }
    }
    if (dongleLost()) {
        if (!dongle_.present()) {
            result.next_due = now + config_.dongle_retry_interval;
            return result;
        }
        // Back: the links are Lost and redo their handshake on their next transfer.
        std::lock_guard lock(mutex_);
        dongle_gone_ = false;
        for (auto& v : vehicles_) {
            v->failures = 0;
            v->next_attempt = Nanos{0};
            v->backoff = Nanos{0};
        }
    }
    {
        std::lock_guard lock(mutex_);
        a = decideLocked(now, result.next_due);
        if (a.kind == Action::Kind::None) {
            ++stats_.idle_steps;
            return result;
        }
    }
    result.worked = true;
    if (a.kind == Action::Kind::Unicast) {
        performUnicast(a, now);
    } else {
        performBroadcast(a);
    }
    return result;
}

void SwarmScheduler::performBroadcast(const Action& a) {
    RadioSettings s;
    {
        std::lock_guard lock(mutex_);
        s = *broadcast_settings_;
    }
    const DongleError e =
        a.second ? dongle_.broadcastPair(s, a.first, *a.second) : dongle_.broadcast(s, a.first);
    if (e == DongleError::Disconnected) {
        dongleGone();
        return;
    }
    const DongleInfo info = dongle_.info();
    std::lock_guard lock(mutex_);
    const unsigned packets = a.second ? 2 : 1;
    stats_.broadcast_usb_transfers +=
        a.second && !(info.double_broadcast && !info.inline_settings) ? 2 : 1;
    if (e != DongleError::None) {
        ++stats_.dongle_errors;
        return;
    }
    stats_.broadcast_packets += packets;
    switch (a.kind) {
        case Action::Kind::Emergency:
            ++stats_.emergency_copies;
            break;
        case Action::Kind::Command:
            ++stats_.command_copies;
            break;
        case Action::Kind::PackedSetpoints:
            stats_.packed_setpoint_packets += packets;
            for (VehicleId v : a.pose_vehicles) {
                if (v < vehicles_.size()) {
                    ++vehicles_[v]->stats.setpoints_sent;
                    ++vehicles_[v]->stats.setpoints_packed;
                }
            }
            break;
        case Action::Kind::Poses:
            stats_.pose_packets_sent += packets;
            for (VehicleId v : a.pose_vehicles) {
                if (v < vehicles_.size()) {
                    ++vehicles_[v]->stats.poses_broadcast;
                }
            }
            break;
        default:
            break;
    }
}

void SwarmScheduler::performUnicast(const Action& a, Nanos now) {
    Link* link;
    {
        std::lock_guard lock(mutex_);
        ScheduledVehicle& v = *vehicles_[a.vehicle];
        link = v.link.get();
        if (a.slot == Slot::Setpoint && v.setpoint) {
            // Replaces an older setpoint still queued after a failed transfer. If that transfer
            // failed with Safelink the link resends the old one first (it must, unchanged).
            link->sendLatest(*v.setpoint, kSetpointKey, Priority::High);
            v.setpoint.reset();
        }
    }
    const Link::TransferReport r = link->transferOnce(true);
    if (r.error == DongleError::Disconnected) {
        dongleGone();
        return;
    }
    std::lock_guard lock(mutex_);
    ++stats_.unicast_transfers;
    ScheduledVehicle& v = *vehicles_[a.vehicle];
    v.last_transfer = now;
    if (r.error != DongleError::None) {
        ++stats_.dongle_errors;
    }
    if (r.poll) {
        ++v.stats.polls;
    } else if (a.slot == Slot::Request) {
        ++v.stats.request_transfers;
    }
    if (!r.poll && a.slot != Slot::Setpoint) {
        v.last_request = now;
    }
    if (r.acked) {
        v.failures = 0;
        v.backoff = Nanos{0};
        v.next_attempt = Nanos{0};
        if (r.delivered) {
            if (a.slot == Slot::Setpoint) {
                ++v.stats.setpoints_sent;
            } else if (a.slot == Slot::Urgent) {
                v.urgent = false;
            }
        }
        // An ack that carried data suggests more is queued on the vehicle when it comes in a
        // burst or answers a request; a lone periodic log packet does not.
        v.drain = r.downlink_data &&
                  (v.last_ack_had_data || now - v.last_request <= config_.drain_after_request);
        v.last_ack_had_data = r.downlink_data;
        return;
    }
    ++v.stats.failed_transfers;
    if (++v.failures >= config_.failures_before_backoff) {
        v.backoff = v.backoff.count() == 0 ? config_.backoff_min
                                           : std::min(config_.backoff_max, v.backoff * 2);
        v.next_attempt = now + v.backoff;
        ++v.stats.backoffs;
    }
}

void SwarmScheduler::dongleGone() {
    std::vector<Link*> links;
    {
        std::lock_guard lock(mutex_);
        if (!dongle_gone_) {
            ++stats_.dongle_losses;
        }
        dongle_gone_ = true;
        next_dongle_probe_ = dongle_.now() + config_.dongle_retry_interval;
        stats_.pose_packets_superseded += poses_.size();
        poses_.clear();
        for (auto& v : vehicles_) {
            links.push_back(v->link.get());
        }
    }
    // Each link learns it itself (its transfer fails at once with Disconnected), so its own
    // state, reason and handler agree with ours.
    for (Link* l : links) {
        if (l->state() != LinkState::Lost) {
            l->transferOnce(true);
        }
    }
}

void SwarmScheduler::runUntil(Nanos t) {
    while (dongle_.now() < t) {
        const StepResult r = step();
        if (!r.worked) {
            idleUntil(std::min(r.next_due, t));
        }
    }
}

void SwarmScheduler::idleUntil(Nanos t) {
    if (auto* emu = dynamic_cast<EmulatedDongle*>(&dongle_);
        emu != nullptr && !emu->config().real_time) {
        emu->advanceTo(t);
        return;
    }
    const Nanos wait = t - dongle_.now();
    if (wait <= Nanos{0}) {
        return;
    }
    std::unique_lock lock(wake_mutex_);
    wake_cv_.wait_for(lock, std::min<Nanos>(wait, std::chrono::milliseconds(50)),
                      [this] { return woken_; });
    woken_ = false;
}

LinkState SwarmScheduler::state(VehicleId v) const {
    std::lock_guard lock(mutex_);
    if (dongle_gone_) {
        return LinkState::Lost;
    }
    return vehicles_.at(v)->link->state();
}

bool SwarmScheduler::dongleLost() const {
    std::lock_guard lock(mutex_);
    return dongle_gone_;
}

SwarmVehicleStats SwarmScheduler::vehicleStats(VehicleId v) const {
    std::lock_guard lock(mutex_);
    const ScheduledVehicle& veh = *vehicles_.at(v);
    SwarmVehicleStats s = veh.stats;
    s.link = veh.link->stats();
    s.state = dongle_gone_ ? LinkState::Lost : veh.link->state();
    return s;
}

SwarmSchedulerStats SwarmScheduler::stats() const {
    std::lock_guard lock(mutex_);
    return stats_;
}

void SwarmScheduler::setStateHandler(StateHandler handler) {
    std::lock_guard lock(mutex_);
    on_state_ = std::move(handler);
}

// --- SwarmRadio ---

SwarmRadio::SwarmRadio(std::vector<std::shared_ptr<Dongle>> dongles, SwarmSchedulerConfig config)
    : config_(config) {
    for (auto& d : dongles) {
        if (!d) {
            throw std::invalid_argument("SwarmRadio: null dongle");
        }
        lanes_.push_back(Lane{std::move(d), nullptr, {}});
    }
}

SwarmRadio::~SwarmRadio() {
    stop();
}

SwarmScheduler& SwarmRadio::laneFor(const RadioSettings& s, std::size_t& index) {
    for (std::size_t i = 0; i < lanes_.size(); ++i) {
        if (lanes_[i].scheduler) {
            const auto r = lanes_[i].scheduler->radioSettings();
            if (r && r->channel == s.channel && r->data_rate == s.data_rate) {
                index = i;
                return *lanes_[i].scheduler;
            }
        }
    }
    for (std::size_t i = 0; i < lanes_.size(); ++i) {
        if (!lanes_[i].scheduler || lanes_[i].scheduler->vehicleCount() == 0) {
            if (!lanes_[i].scheduler) {
                lanes_[i].scheduler = std::make_unique<SwarmScheduler>(*lanes_[i].dongle, config_);
            }
            index = i;
            return *lanes_[i].scheduler;
        }
    }
    throw std::runtime_error("SwarmRadio: channel " + std::to_string(s.channel) + "/" +
                             std::string(toString(s.data_rate)) + " needs a dongle; all " +
                             std::to_string(lanes_.size()) + " serve other channels");
}

SwarmRadio::VehicleRef SwarmRadio::addVehicle(LinkConfig config, std::optional<uint8_t> mocap_id) {
    std::lock_guard lock(mutex_);
    if (running_) {
        throw std::logic_error("SwarmRadio: add vehicles before start()");
    }
    std::size_t lane = 0;
    SwarmScheduler& s = laneFor(config.radio, lane);
    return VehicleRef{lane, s.addVehicle(std::move(config), mocap_id)};
}

SwarmRadio::VehicleRef SwarmRadio::addVehicle(std::string_view uri,
                                              std::optional<uint8_t> mocap_id) {
    return addVehicle(LinkConfig::fromUri(parseUri(uri)), mocap_id);
}

std::size_t SwarmRadio::schedulerCount() const {
    std::lock_guard lock(mutex_);
    return lanes_.size();
}

SwarmScheduler& SwarmRadio::scheduler(std::size_t i) {
    std::lock_guard lock(mutex_);
    Lane& l = lanes_.at(i);
    if (!l.scheduler) {
        l.scheduler = std::make_unique<SwarmScheduler>(*l.dongle, config_);
    }
    return *l.scheduler;
}

Link& SwarmRadio::link(const VehicleRef& v) {
    return scheduler(v.scheduler).link(v.id);
}

void SwarmRadio::submitPoses(std::span<const MocapPose> frame) {
    std::lock_guard lock(mutex_);
    for (auto& l : lanes_) {
        if (l.scheduler) {
            l.scheduler->submitPoses(frame);
        }
    }
}

bool SwarmRadio::submitSetpoint(const VehicleRef& v, const ns::crtp::Packet& setpoint) {
    return scheduler(v.scheduler).submitSetpoint(v.id, setpoint);
}

void SwarmRadio::takeoffAll(float height_m, float duration_s, uint8_t group_mask) {
    std::lock_guard lock(mutex_);
    for (auto& l : lanes_) {
        if (l.scheduler) {
            l.scheduler->takeoffAll(height_m, duration_s, group_mask);
        }
    }
}

void SwarmRadio::landAll(float height_m, float duration_s, uint8_t group_mask) {
    std::lock_guard lock(mutex_);
    for (auto& l : lanes_) {
        if (l.scheduler) {
            l.scheduler->landAll(height_m, duration_s, group_mask);
        }
    }
}

void SwarmRadio::emergencyStopAll() {
    std::lock_guard lock(mutex_);
    for (auto& l : lanes_) {
        if (l.scheduler) {
            l.scheduler->emergencyStopAll();
        }
    }
}

LinkState SwarmRadio::state(const VehicleRef& v) const {
    std::lock_guard lock(mutex_);
    return lanes_.at(v.scheduler).scheduler->state(v.id);
}

void SwarmRadio::start() {
    std::lock_guard lock(mutex_);
    if (running_) {
        return;
    }
    running_ = true;
    for (auto& l : lanes_) {
        if (!l.scheduler) {
            continue;
        }
        SwarmScheduler* s = l.scheduler.get();
        l.worker = std::thread([this, s] {
            while (running_) {
                const auto r = s->step();
                if (!r.worked) {
                    const auto now = s->now();
                    s->idleUntil(std::min(r.next_due, now + std::chrono::milliseconds(5)));
                }
            }
        });
    }
}

void SwarmRadio::stop() {
    std::vector<std::thread> workers;
    {
        std::lock_guard lock(mutex_);
        running_ = false;
        for (auto& l : lanes_) {
            if (l.worker.joinable()) {
                workers.push_back(std::move(l.worker));
            }
        }
    }
    for (auto& w : workers) {
        w.join();
    }
}

bool SwarmRadio::running() const {
    return running_;
}

void SwarmRadio::runUntil(std::chrono::nanoseconds t) {
    std::vector<SwarmScheduler*> schedulers;
    {
        std::lock_guard lock(mutex_);
        for (auto& l : lanes_) {
            if (l.scheduler) {
                schedulers.push_back(l.scheduler.get());
            }
        }
    }
    for (SwarmScheduler* s : schedulers) {
        s->runUntil(t);
    }
}

}  // namespace ns::radio
