#include "firmware/services/prop_test.hpp"

#include "firmware/services/text.hpp"

namespace ns::fw {

void PropTest::Accumulator::add(const std::array<float, 3>& a, float vbat_V, float current_A) {
    if (n == 0) {
        shift = a;
        vbat_start = vbat_V;
        vbat_min = vbat_V;
        current_max = current_A;
    }
    current_sum += current_A;
    current_max = current_A > current_max ? current_A : current_max;
    for (std::size_t k = 0; k < 3; ++k) {
        const float d = a[k] - shift[k];
        sum[k] += d;
        sum_sq[k] += d * d;
    }
    vbat_min = vbat_V < vbat_min ? vbat_V : vbat_min;
    ++n;
}

PropTest::Window PropTest::Accumulator::result() const {
    Window w;
    if (n < 2) {
        return w;
    }
    const float nf = static_cast<float>(n);
    std::array<float, 3> var{};
    for (std::size_t k = 0; k < 3; ++k) {
        const float mean = sum[k] / nf;
        const float v = sum_sq[k] / nf - mean * mean;
        var[k] = v > 0.0f ? v : 0.0f;
    }
    w.var_xy = var[0] + var[1];
    w.var_z = var[2];
    w.sag_V = vbat_start - vbat_min;
    w.current_mean_A = current_sum / nf;
    w.current_peak_A = current_max;
    return w;
}

PropTest::PropTest(Vehicle& vehicle, Console& console, const Supervisor& supervisor)
    : vehicle_(vehicle), console_(console), supervisor_(supervisor) {}

const char* PropTest::refusal() const {
    if (supervisor_.locked()) {
        return "emergency stop latched";
    }
    const FlightState s = vehicle_.state();
    if (s != FlightState::Idle && s != FlightState::Landed) {
        return s == FlightState::Emergency ? "emergency stop" : "flying";
    }
    return nullptr;
}

bool PropTest::start(std::uint32_t now_ms) {
    const char* why = running() ? "a test is running" : refusal();
    if (why == nullptr) {
        for (float m : vehicle_.motorCommands()) {
            why = m != 0.0f ? "motors running" : why;
        }
    }
    if (why == nullptr && !vehicle_.setMotorTest({0.0f, 0.0f, 0.0f, 0.0f})) {
        why = "an external controller owns the motors";
    }
    if (why != nullptr) {
        Line l;
        console_.print(l.add("HEALTH: propeller test refused: ").add(why).add("\n").view());
        return false;
    }
    console_.print("HEALTH: propeller test, each motor 50 ms at full thrust\n");
    phase_ = Phase::Running;
    start_ms_ = now_ms;
    acc_ = {};
    floor_ = {};
    motors_ = {};
    pass_bits_ = 0;
    verdict_ = 0;
    return true;
}

void PropTest::abort(const char* why) {
    vehicle_.clearMotorTest();
    phase_ = Phase::Idle;
    pass_bits_ = 0;
    Line l;
    console_.print(l.add("HEALTH: propeller test aborted: ").add(why).add("\n").view());
}

void PropTest::tick(std::uint32_t now_ms, float vbat_V, float current_A) {
    if (phase_ == Phase::Verdicts) {
        printVerdict(verdict_++);  // one line a tick: the console buffer stays small
        return;
    }
    if (phase_ != Phase::Running) {
        return;
    }
    if (const char* why = refusal()) {
        abort(why);
        return;
    }
    runStep(now_ms - start_ms_, vbat_V, current_A);
}

void PropTest::runStep(std::uint32_t t_ms, float vbat_V, float current_A) {
    const TelemetryFrame& tel = vehicle_.telemetry();
    const std::array<float, 3> a{tel.acc_x, tel.acc_y, tel.acc_z};
    if (t_ms < kFloor_ms) {
        acc_.add(a, vbat_V, current_A);
        if (t_ms + 1 == kFloor_ms) {
            finishWindow(-1);
        }
        return;
    }
    const std::uint32_t u = t_ms - kFloor_ms;
    const int motor = static_cast<int>(u / kPeriod_ms);
    if (motor >= 4) {
        vehicle_.clearMotorTest();
        phase_ = Phase::Verdicts;
        return;
    }
    const std::uint32_t within = u % kPeriod_ms;
    driveMotor(within < kOn_ms ? motor : -1);
    if (within < kWindow_ms) {
        acc_.add(a, vbat_V, current_A);
        if (within + 1 == kWindow_ms) {
            finishWindow(motor);
        }
    }
}

void PropTest::driveMotor(int active) {
    std::array<float, 4> u{};
    if (active >= 0) {
        u[static_cast<std::size_t>(active)] = vehicle_.params().allocation.motor_max_N;
    }
    if (!vehicle_.setMotorTest(u)) {
        abort("the vehicle took the motors back");
    }
}

void PropTest::finishWindow(int index) {
    const Window w = acc_.result();
    acc_ = {};
    Line l;
    if (index < 0) {
        floor_ = w;
        l.add("HEALTH: Acc noise floor variance X+Y:").fixed(w.var_xy, 4).add(", (Z:");
        l.fixed(w.var_z, 4).add(")\n");
    } else {
        motors_[static_cast<std::size_t>(index)] = w;
        l.add("HEALTH: Motor M").add(static_cast<std::int32_t>(index + 1)).add(" variance X+Y: ");
        l.fixed(w.var_xy, 4).add(" (Z:").fixed(w.var_z, 4).add("), voltage sag:");
        l.fixed(w.sag_V, 2).add(", current rise:");
        l.fixed(w.current_peak_A - floor_.current_mean_A, 2).add("\n");
    }
    console_.print(l.view());
}

void PropTest::printVerdict(int motor) {
    if (motor >= 4) {
        pass_bits_ |= kFinishedBit;
        ++count_;
        phase_ = Phase::Idle;
        Line l;
        l.add("HEALTH: propeller test done, motorPass 0x").hex(pass_bits_, 2).add("\n");
        console_.print(l.view());
        return;
    }
    const Window& w = motors_[static_cast<std::size_t>(motor)];
    const bool pass = passed(w);
    if (pass) {
        pass_bits_ = static_cast<std::uint8_t>(pass_bits_ | (1u << motor));
    }
    Line l;
    l.add("HEALTH: Propeller test on M").add(static_cast<std::int32_t>(motor + 1));
    l.add(pass ? " [PASS]. low: " : " [FAIL]. low: ").fixed(varianceLow(), 4);
    l.add(", measured: ").fixed(w.var_xy, 4).add(", current: ");
    l.fixed(w.current_peak_A - floor_.current_mean_A, 2).add(" A\n");
    console_.print(l.view());
}

float PropTest::varianceLow() const {
    const float f = floor_.var_xy * kFloorFactor;
    return f > kMinVariance ? f : kMinVariance;
}

bool PropTest::passed(const Window& w) const {
    return w.var_xy > varianceLow() || w.current_peak_A - floor_.current_mean_A > kMinCurrentRise_A;
}

}  // namespace ns::fw
