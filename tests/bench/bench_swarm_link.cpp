// How many vehicles one emulated Crazyradio serves with the swarm scheduler at 100 Hz packed
// poses + 50 Hz setpoints + 10 Hz telemetry each. Not a test: a program that searches the
// largest N for which every vehicle's achieved rates are within 95 % of those targets, on the
// emulated dongle's virtual clock (USB transfer costs + nRF24 air time, radio/air/air_time.hpp),
// for each dongle model, prints a breakdown of where the time goes, and ends with one JSON line.
//
//   bench_swarm_link [--seconds S] [--max N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "radio/air/air_time.hpp"
#include "tests/radio/swarm_rig.hpp"

namespace {

using namespace std::chrono_literals;
using fake::SwarmRig;

constexpr double kPoseHz = 100.0;
constexpr double kSetpointHz = 50.0;
constexpr double kTelemetryHz = 10.0;
constexpr double kCriterion = 0.95;

struct Model {
    const char* name;
    ns::radio::DongleModel model;
    bool inline_mode;
    bool pack_setpoints;  // nanoswarm packed setpoint broadcasts (SwarmSchedulerConfig)
};

struct Outcome {
    int vehicles = 0;
    bool pass = false;
    double min_pose_hz = 0, min_setpoint_hz = 0, min_telemetry_hz = 0;
    double usb_share = 0, air_share = 0;  // of the measured wall of virtual time
    double control_per_s = 0, bulk_per_s = 0;
    double broadcast_usb_per_s = 0, unicast_per_s = 0, polls_per_s = 0;
    std::string limit;      // which target failed first
    bool content_ok = true;  // every vehicle's setpoints and poses carried its own values
};

Outcome measure(const Model& m, int n, std::chrono::milliseconds seconds) {
    ns::radio::EmulatedDongleConfig dc;
    dc.model = m.model;
    dc.inline_settings = m.inline_mode;
    ns::radio::SwarmSchedulerConfig sc;
    sc.pack_setpoints = m.pack_setpoints;
    SwarmRig rig(n, dc, sc);
    // Telemetry is counted where it arrives: log data packets handed to each vehicle's link.
    auto telemetry = std::make_shared<std::vector<std::size_t>>(rig.vehicles.size(), 0);
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        rig.vehicles[i]->telemetry_period =
            std::chrono::milliseconds(static_cast<int>(1000 / kTelemetryHz));
        rig.scheduler->link(i).setReceiveHandler([telemetry, i](const ns::crtp::Packet& p) {
            if (p.is(ns::crtp::Port::Log, 2)) {
                ++(*telemetry)[i];
            }
        });
    }
    rig.run(500ms, rig.standardLoad());  // connect, settle
    std::vector<std::size_t> sp0, pose0, tel0;
    uint64_t polls0 = 0;
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        sp0.push_back(rig.vehicles[i]->setpointCount());
        pose0.push_back(rig.vehicles[i]->poseCount());
        tel0.push_back((*telemetry)[i]);
        polls0 += rig.scheduler->vehicleStats(i).polls;
    }
    const auto d0 = rig.dongle->stats();
    const auto s0 = rig.scheduler->stats();
    const auto t0 = rig.now();
    rig.run(seconds, rig.standardLoad());
    const double dt = std::chrono::duration<double>(rig.now() - t0).count();
    const auto d1 = rig.dongle->stats();
    const auto s1 = rig.scheduler->stats();

    Outcome o;
    o.vehicles = n;
    o.min_pose_hz = o.min_setpoint_hz = o.min_telemetry_hz = 1e9;
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        o.min_pose_hz = std::min(o.min_pose_hz, (rig.vehicles[i]->poseCount() - pose0[i]) / dt);
        o.min_setpoint_hz =
            std::min(o.min_setpoint_hz, (rig.vehicles[i]->setpointCount() - sp0[i]) / dt);
        o.min_telemetry_hz = std::min(o.min_telemetry_hz, ((*telemetry)[i] - tel0[i]) / dt);
        // What arrived must be this vehicle's own setpoint and pose (rig: x = 0.1 m × index).
        std::lock_guard lock(rig.vehicles[i]->mutex());
        const float want_x = 0.1f * static_cast<float>(i);
        if (!rig.vehicles[i]->poses.empty() &&
            std::fabs(rig.vehicles[i]->poses.back().pose.x_m - want_x) > 0.002f) {
            o.content_ok = false;
        }
        if (m.pack_setpoints &&
            (rig.vehicles[i]->packed_setpoints.empty() ||
             std::fabs(rig.vehicles[i]->packed_setpoints.back().position_m[0] - want_x) > 0.002f)) {
            o.content_ok = false;
        }
    }
    o.usb_share = std::chrono::duration<double>(d1.usb_time - d0.usb_time).count() / dt;
    o.air_share = std::chrono::duration<double>(d1.air_time - d0.air_time).count() / dt;
    o.control_per_s = (d1.control_transfers - d0.control_transfers) / dt;
    o.bulk_per_s = (d1.bulk_transfers - d0.bulk_transfers) / dt;
    o.broadcast_usb_per_s = (s1.broadcast_usb_transfers - s0.broadcast_usb_transfers) / dt;
    o.unicast_per_s = (s1.unicast_transfers - s0.unicast_transfers) / dt;
    uint64_t polls = 0;
    for (std::size_t i = 0; i < rig.vehicles.size(); ++i) {
        polls += rig.scheduler->vehicleStats(i).polls;
    }
    o.polls_per_s = static_cast<double>(polls - polls0) / dt;
    const bool pose_ok = o.min_pose_hz >= kCriterion * kPoseHz;
    const bool sp_ok = o.min_setpoint_hz >= kCriterion * kSetpointHz;
    const bool tel_ok = o.min_telemetry_hz >= kCriterion * kTelemetryHz;
    o.pass = pose_ok && sp_ok && tel_ok && o.content_ok;
    o.limit = !pose_ok        ? "poses"
              : !sp_ok        ? "setpoints"
              : !tel_ok       ? "telemetry"
              : !o.content_ok ? "content"
                              : "";
    return o;
}

struct Result {
    Model model;
    ns::radio::UsbTiming usb;
    Outcome best;
    Outcome first_fail;
};

Result search(const Model& m, int max_n, std::chrono::milliseconds seconds) {
    Result r{m,
             m.model == ns::radio::DongleModel::Crazyradio2 ? ns::radio::UsbTiming::crazyradio2()
                                                            : ns::radio::UsbTiming::crazyradioPA(),
             {},
             {}};
    // Rates fall monotonically with N once the channel is full; stop after two failures in a row
    // (one N can fail from phase effects of the 20 ms setpoint grid and the next pass).
    int fails = 0;
    for (int n = 1; n <= max_n && fails < 2; ++n) {
        const Outcome o = measure(m, n, seconds);
        if (o.pass) {
            r.best = o;
            fails = 0;
        } else {
            if (fails == 0) {
                r.first_fail = o;
            }
            ++fails;
        }
    }
    return r;
}

double us(std::chrono::nanoseconds t) {
    return std::chrono::duration<double, std::micro>(t).count();
}

// Modelled cost per vehicle and second of the three streams (the schedule's floor), in ms of
// dongle time per vehicle-second. Unicast setpoints bring the telemetry back in their acks; packed
// (broadcast) setpoints cannot, so then each 10 Hz log packet costs one poll.
double printBudget(const Result& r) {
    using namespace ns::radio::airtime;
    const auto rate = ns::radio::DataRate::k2M;
    const Nanos ard = ardWait(ns::radio::ardForAckBytes(32), rate);
    const double usb_uni = us(r.usb.bulk_out + r.usb.bulk_in);
    const double usb_bc = r.model.inline_mode ? usb_uni : us(r.usb.bulk_out);
    const double pose_air = us(noAckTransmission(rate, 24));  // header + [9] + 2 × 11
    // PA: two equal broadcasts share one USB transfer (double broadcast); inline mode cannot.
    const double pose_per_vehicle =
        r.model.inline_mode ? (usb_bc + pose_air) / 2 : (usb_bc + 2 * pose_air) / 4;
    double sp_per_vehicle = 0, tel_per_vehicle = 0;
    if (r.model.pack_setpoints) {
        const double packed_air = us(noAckTransmission(rate, 31));  // header + 3 × 10
        sp_per_vehicle =
            r.model.inline_mode ? (usb_bc + packed_air) / 3 : (usb_bc + 2 * packed_air) / 6;
        // A poll (null packet up) whose ack carries one log packet (header + id + 3 + 24 bytes).
        tel_per_vehicle = usb_uni + us(ackedExchange(rate, 1, 29, 0, ard)) +
                          (r.model.inline_mode ? 0.0 : us(r.usb.control_transfer));
    } else {
        sp_per_vehicle = usb_uni + us(ackedExchange(rate, 18, 1, 0, ard)) +
                         (r.model.inline_mode ? 0.0 : us(r.usb.control_transfer));
    }
    std::printf(
        "  budget per vehicle: poses %.0f us x %.0f/s = %.1f ms/s, setpoints %.0f us x %.0f/s = "
        "%.1f ms/s, telemetry polls %.0f us x %.0f/s = %.1f ms/s%s\n",
        pose_per_vehicle, kPoseHz, pose_per_vehicle * kPoseHz / 1000, sp_per_vehicle, kSetpointHz,
        sp_per_vehicle * kSetpointHz / 1000, tel_per_vehicle, kTelemetryHz,
        tel_per_vehicle * kTelemetryHz / 1000,
        r.model.inline_mode ? "" : " (incl. one SET_RADIO_ADDRESS per unicast)");
    if (!r.model.inline_mode) {
        std::printf(
            "  plus per 10 ms mocap frame: switch to broadcast and back (address + ack mode) = "
            "%.1f ms/s\n",
            3 * us(r.usb.control_transfer) * kPoseHz / 1000);
    }
    return (pose_per_vehicle * kPoseHz + sp_per_vehicle * kSetpointHz +
            tel_per_vehicle * kTelemetryHz) /
           1000;
}

}  // namespace

int main(int argc, char** argv) {
    int seconds = 3;
    int max_n = 48;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--seconds") == 0 && i + 1 < argc) {
            seconds = std::max(1, std::atoi(argv[++i]));
        } else if (std::strcmp(argv[i], "--max") == 0 && i + 1 < argc) {
            max_n = std::max(1, std::atoi(argv[++i]));
        }
    }
    const std::vector<Model> models = {
        {"Crazyradio PA", ns::radio::DongleModel::CrazyradioPA, false, false},
        {"Crazyradio 2.0 (PA-compatible mode)", ns::radio::DongleModel::Crazyradio2, false, false},
        {"Crazyradio 2.0 (inline mode)", ns::radio::DongleModel::Crazyradio2, true, false},
        {"Crazyradio PA, packed setpoints", ns::radio::DongleModel::CrazyradioPA, false, true},
        {"Crazyradio 2.0 (inline mode), packed setpoints", ns::radio::DongleModel::Crazyradio2,
         true, true},
    };
    std::vector<Result> results;
    std::vector<double> budgets;
    for (const Model& m : models) {
        results.push_back(search(m, max_n, std::chrono::seconds(seconds)));
        const Result& r = results.back();
        std::printf("%s: %d vehicles per dongle\n", m.name, r.best.vehicles);
        budgets.push_back(printBudget(r));
        const Outcome& b = r.best;
        std::printf(
            "  at %d: min rates poses %.1f Hz, setpoints %.1f Hz, telemetry %.1f Hz; USB busy "
            "%.0f %%, air busy %.0f %%; %.0f control + %.0f bulk transfers/s (%.0f broadcast, %.0f "
            "unicast, %.0f polls)\n",
            b.vehicles, b.min_pose_hz, b.min_setpoint_hz, b.min_telemetry_hz, 100 * b.usb_share,
            100 * b.air_share, b.control_per_s, b.bulk_per_s, b.broadcast_usb_per_s,
            b.unicast_per_s, b.polls_per_s);
        if (r.first_fail.vehicles > 0) {
            std::printf("  at %d: %s fall short (poses %.1f, setpoints %.1f, telemetry %.1f Hz)\n",
                        r.first_fail.vehicles, r.first_fail.limit.c_str(), r.first_fail.min_pose_hz,
                        r.first_fail.min_setpoint_hz, r.first_fail.min_telemetry_hz);
        }
    }
    for (std::size_t i = 0; i < results.size(); ++i) {
        std::printf(
            "floor with the %s: %.1f ms of dongle time per vehicle-second -> at most %.1f "
            "vehicles (20 need <= 50 ms)\n",
            results[i].model.name, budgets[i], 1000.0 / budgets[i]);
    }
    int standard_best = 0;
    for (const Result& r : results) {
        if (!r.model.pack_setpoints) {
            standard_best = std::max(standard_best, r.best.vehicles);
        }
    }
    const auto best = std::max_element(
        results.begin(), results.end(),
        [](const auto& a, const auto& b) { return a.best.vehicles < b.best.vehicles; });

    std::string json = "{\"vehicles_per_dongle\": " + std::to_string(best->best.vehicles);
    json += ", \"dongle_model\": \"" + std::string(best->model.name) + "\"";
    json += ", \"packed_setpoints\": " + std::string(best->model.pack_setpoints ? "true" : "false");
    json += ", \"vehicles_per_dongle_standard_crtp\": " + std::to_string(standard_best);
    json += ", \"data_rate\": \"2M\", \"channel\": 80";
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  ", \"targets_hz\": {\"packed_poses\": %.0f, \"setpoints\": %.0f, \"telemetry\": "
                  "%.0f}, \"criterion\": %.2f, \"measured_seconds\": %d, \"goal\": 20, "
                  "\"crazyswarm_reported\": 15",
                  kPoseHz, kSetpointHz, kTelemetryHz, kCriterion, seconds);
    json += buf;
    json += ", \"models\": [";
    for (std::size_t i = 0; i < results.size(); ++i) {
        const Result& r = results[i];
        std::snprintf(
            buf, sizeof buf,
            "%s{\"model\": \"%s\", \"inline_mode\": %s, \"double_broadcast\": %s, "
            "\"packed_setpoints\": %s, \"floor_ms_per_vehicle_s\": %.1f, "
            "\"usb_control_us\": %.0f, \"usb_bulk_out_us\": %.0f, \"usb_bulk_in_us\": %.0f, "
            "\"vehicles\": %d, \"usb_busy\": %.3f, \"air_busy\": %.3f, "
            "\"busy_ms_per_vehicle_s\": %.1f, \"limit_at_next\": \"%s\"}",
            i == 0 ? "" : ", ", r.model.name, r.model.inline_mode ? "true" : "false",
            r.model.inline_mode ? "false" : "true", r.model.pack_setpoints ? "true" : "false",
            budgets[i], us(r.usb.control_transfer), us(r.usb.bulk_out), us(r.usb.bulk_in),
            r.best.vehicles, r.best.usb_share, r.best.air_share,
            r.best.vehicles > 0 ? 1000.0 * (r.best.usb_share + r.best.air_share) / r.best.vehicles
                                : 0.0,
            r.first_fail.limit.c_str());
        json += buf;
    }
    json +=
        "], \"air_model\": \"nRF24 ESB 2M: 73 overhead bits + payload, 130 us PLL settle per "
        "radio turn, ARD per Crazyradio table\", \"measured_at\": \"poses and setpoints "
        "decoded by each vehicle (own id, own values), telemetry = log packets at each link\"}";
    std::printf("%s\n", json.c_str());
    return 0;
}
