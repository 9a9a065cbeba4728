#include "app/station/pilot_mode.hpp"

#include <gtest/gtest.h>

#include <array>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace ns::station {
namespace {

using ns::FlightState;

const PilotTimings kTimings{4.0, 6.0, 2.0};

constexpr std::array<PilotMode, 9> kModes = {
    PilotMode::Grounded, PilotMode::TakingOff, PilotMode::Hovering,
    PilotMode::Moving,   PilotMode::Landing,   PilotMode::Touchdown,
    PilotMode::Manual,   PilotMode::Stopped,   PilotMode::LinkLost};

// Every answer fsm.state can give, and none (no telemetry, or none fresh).
const std::vector<std::optional<FlightState>> kFlightStates = {std::nullopt,
                                                               FlightState::Idle,
                                                               FlightState::TakingOff,
                                                               FlightState::Flying,
                                                               FlightState::CollisionReaction,
                                                               FlightState::Landing,
                                                               FlightState::Landed,
                                                               FlightState::Emergency};

bool onTheGround(std::optional<FlightState> s) {
    return s == FlightState::Landed || s == FlightState::Idle || s == FlightState::Emergency;
}

PilotModeState state(PilotMode mode, double since_s = 10.0) {
    PilotModeState s;
    s.mode = mode;
    s.since_s = since_s;
    return s;
}

// A take-off commanded at 10 s with a 2 s climb: climb ends at 12 s, gives up after 16 s.
PilotModeState takingOff() {
    return enterTakeoff(PilotModeState{}, 10.0, 2.0, kTimings);
}

// A LAND_2 hand-over at 10 s: touch-down expected by 16 s.
PilotModeState touchdown(int requestsBefore = 0) {
    PilotModeState s;
    s.land_requests = requestsBefore;
    return enterTouchdown(s, 10.0, kTimings);
}

PilotFacts facts(double now_s, std::optional<FlightState> fsm = std::nullopt) {
    PilotFacts f;
    f.now_s = now_s;
    f.flight_state = fsm;
    f.link_up = true;
    return f;
}

PilotStep step(const PilotModeState& s, const PilotFacts& f) {
    return stepPilotMode(s, f, kTimings);
}

bool quiet(const PilotActions& a) {
    return !a.hold && !a.hand_over_landing && a.setpoints == SetpointAction::Keep && !a.note;
}

// --- entries ------------------------------------------------------------------------------------

TEST(PilotModeEntry, EnterModeSetsTheModeAndItsStartAndKeepsTheRest) {
    PilotModeState s = touchdown(1);
    const PilotModeState e = enterMode(s, PilotMode::Hovering, 42.0);
    EXPECT_EQ(e.mode, PilotMode::Hovering);
    EXPECT_DOUBLE_EQ(e.since_s, 42.0);
    EXPECT_DOUBLE_EQ(e.deadline_s, s.deadline_s);
    EXPECT_EQ(e.land_requests, 2);
}

TEST(PilotModeEntry, TakeoffDeadlineIsTheClimbPlusTheTimeout) {
    const PilotModeState s = takingOff();
    EXPECT_EQ(s.mode, PilotMode::TakingOff);
    EXPECT_DOUBLE_EQ(s.since_s, 10.0);
    EXPECT_DOUBLE_EQ(s.takeoff_duration_s, 2.0);
    EXPECT_DOUBLE_EQ(s.deadline_s, 16.0);
}

TEST(PilotModeEntry, TouchdownCountsTheRequestAndSetsItsDeadline) {
    const PilotModeState s = touchdown(2);
    EXPECT_EQ(s.mode, PilotMode::Touchdown);
    EXPECT_DOUBLE_EQ(s.since_s, 10.0);
    EXPECT_DOUBLE_EQ(s.deadline_s, 16.0);
    EXPECT_EQ(s.land_requests, 3);
}

// --- on the ground, stopped, manual -------------------------------------------------------------

TEST(PilotMode, GroundedAndStoppedStreamNothingWhateverTheVehicleSays) {
    for (PilotMode m : {PilotMode::Grounded, PilotMode::Stopped}) {
        for (const auto& fsm : kFlightStates) {
            for (bool lost : {false, true}) {
                PilotFacts f = facts(100.0, fsm);
                f.link_lost = lost;
                const PilotStep out = step(state(m), f);
                EXPECT_EQ(out.state.mode, m);
                EXPECT_DOUBLE_EQ(out.state.since_s, 10.0);
                EXPECT_EQ(out.actions.setpoints, SetpointAction::StopStreaming);
                EXPECT_FALSE(out.actions.note);
                EXPECT_FALSE(out.actions.hold);
                EXPECT_FALSE(out.actions.hand_over_landing);
            }
        }
    }
}

TEST(PilotMode, ManualStreamsThePilotAndStaysManual) {
    for (const auto& fsm : kFlightStates) {
        const PilotStep out = step(state(PilotMode::Manual), facts(100.0, fsm));
        EXPECT_EQ(out.state.mode, PilotMode::Manual);
        EXPECT_EQ(out.actions.setpoints, SetpointAction::StreamManual);
        EXPECT_FALSE(out.actions.note);
    }
}

// --- taking off ---------------------------------------------------------------------------------

TEST(PilotModeTakeoff, FlyingWithThePlannerHoveringEndsItEarly) {
    PilotFacts f = facts(11.0, FlightState::Flying);
    f.planner_hovering = true;
    const PilotStep out = step(takingOff(), f);
    EXPECT_EQ(out.state.mode, PilotMode::Hovering);
    EXPECT_DOUBLE_EQ(out.state.since_s, 11.0);
    EXPECT_EQ(out.actions.hold, HoldAt::TakeoffGoal);
    EXPECT_EQ(out.actions.setpoints, SetpointAction::StreamPlan);
    EXPECT_EQ(out.actions.note, PilotNote::Airborne);
}

TEST(PilotModeTakeoff, FlyingEndsItWhenTheClimbTimeIsUp) {
    EXPECT_EQ(step(takingOff(), facts(11.99, FlightState::Flying)).state.mode,
              PilotMode::TakingOff);
    EXPECT_EQ(step(takingOff(), facts(12.0, FlightState::Flying)).state.mode, PilotMode::Hovering);
}

TEST(PilotModeTakeoff, ThePlannerAloneDoesNotEndIt) {
    for (const auto& fsm : kFlightStates) {
        if (fsm == FlightState::Flying || !fsm) {
            continue;
        }
        PilotFacts f = facts(13.0, fsm);
        f.planner_hovering = true;
        const PilotStep out = step(takingOff(), f);
        EXPECT_EQ(out.state.mode, PilotMode::TakingOff) << static_cast<int>(*fsm);
        EXPECT_TRUE(quiet(out.actions));
    }
}

TEST(PilotModeTakeoff, WithoutTelemetryTimeDecidesAfterAMargin) {
    const double climbEnd_s = 12.0;
    EXPECT_EQ(step(takingOff(), facts(climbEnd_s + kBlindTakeoffMargin_s - 0.01)).state.mode,
              PilotMode::TakingOff);
    const PilotStep out = step(takingOff(), facts(climbEnd_s + kBlindTakeoffMargin_s));
    EXPECT_EQ(out.state.mode, PilotMode::Hovering);
    EXPECT_EQ(out.actions.note, PilotNote::Airborne);
    EXPECT_EQ(out.actions.hold, HoldAt::TakeoffGoal);
}

TEST(PilotModeTakeoff, GivesUpAfterTheDeadlineKeepingItsStart) {
    EXPECT_EQ(step(takingOff(), facts(16.0, FlightState::TakingOff)).state.mode,
              PilotMode::TakingOff);  // the deadline itself still waits
    const PilotStep out = step(takingOff(), facts(16.01, FlightState::TakingOff));
    EXPECT_EQ(out.state.mode, PilotMode::Grounded);
    EXPECT_DOUBLE_EQ(out.state.since_s, 10.0);
    EXPECT_EQ(out.actions.note, PilotNote::TakeoffIncomplete);
    EXPECT_FALSE(out.actions.hold);
    EXPECT_EQ(out.actions.setpoints, SetpointAction::Keep);
}

TEST(PilotModeTakeoff, DoneWithTheLinkLostHoversWithoutStreaming) {
    PilotFacts f = facts(12.0, FlightState::Flying);
    f.link_lost = true;
    const PilotStep out = step(takingOff(), f);
    EXPECT_EQ(out.state.mode, PilotMode::Hovering);
    EXPECT_EQ(out.actions.setpoints, SetpointAction::Keep);
}

TEST(PilotModeTakeoff, WaitingIsQuiet) {
    for (const auto& fsm : kFlightStates) {
        const PilotStep out = step(takingOff(), facts(11.0, fsm));
        EXPECT_EQ(out.state.mode, PilotMode::TakingOff);
        EXPECT_TRUE(quiet(out.actions));
    }
}

// --- touch-down ---------------------------------------------------------------------------------

TEST(PilotModeTouchdown, OnTheGroundIsLandedAndForgetsTheRequests) {
    for (const auto& fsm : kFlightStates) {
        if (!onTheGround(fsm)) {
            continue;
        }
        const PilotStep out = step(touchdown(2), facts(11.0, fsm));
        EXPECT_EQ(out.state.mode, PilotMode::Grounded);
        EXPECT_DOUBLE_EQ(out.state.since_s, 11.0);
        EXPECT_EQ(out.state.land_requests, 0);
        EXPECT_EQ(out.actions.note, PilotNote::Landed);
        EXPECT_FALSE(out.actions.hand_over_landing);
    }
}

TEST(PilotModeTouchdown, InTheAirItWaitsUntilTheDeadline) {
    for (const auto& fsm : kFlightStates) {
        if (!fsm || onTheGround(fsm)) {
            continue;
        }
        const PilotStep out = step(touchdown(), facts(16.0, fsm));
        EXPECT_EQ(out.state.mode, PilotMode::Touchdown);
        EXPECT_TRUE(quiet(out.actions));
    }
}

TEST(PilotModeTouchdown, PastTheDeadlineItAsksAgainUpToTheLimit) {
    PilotModeState s = touchdown();  // the first request
    double now_s = 10.0;
    for (int request = 2; request <= kMaxLandRequests; ++request) {
        now_s = s.deadline_s + 0.01;
        const PilotStep out = step(s, facts(now_s, FlightState::Flying));
        ASSERT_EQ(out.state.mode, PilotMode::Touchdown);
        EXPECT_TRUE(out.actions.hand_over_landing);
        EXPECT_EQ(out.actions.note, PilotNote::LandAgain);
        EXPECT_EQ(out.state.land_requests, request);
        EXPECT_DOUBLE_EQ(out.state.since_s, now_s);
        EXPECT_DOUBLE_EQ(out.state.deadline_s, now_s + kTimings.touchdown_timeout_s);
        s = out.state;
    }
    const PilotStep out = step(s, facts(s.deadline_s + 0.01, FlightState::Flying));
    EXPECT_EQ(out.state.mode, PilotMode::Grounded);
    EXPECT_FALSE(out.actions.hand_over_landing);
    EXPECT_EQ(out.actions.note, PilotNote::TouchdownAssumed);
    EXPECT_DOUBLE_EQ(out.state.since_s, now_s);  // a give-up keeps the start
    EXPECT_EQ(out.state.land_requests, 0);
}

// A give-up used to keep its count: the vehicle's next landing then gave up at its first missed
// deadline without asking again.
TEST(PilotModeTouchdown, AfterAGiveUpTheNextLandingAsksAgain) {
    PilotModeState s = touchdown(kMaxLandRequests - 1);  // the last request of a landing
    const PilotStep gaveUp = step(s, facts(s.deadline_s + 0.01, FlightState::Flying));
    ASSERT_EQ(gaveUp.actions.note, PilotNote::TouchdownAssumed);
    const PilotModeState next = enterTouchdown(gaveUp.state, 100.0, kTimings);
    EXPECT_EQ(next.land_requests, 1);
    const PilotStep again = step(next, facts(next.deadline_s + 0.01, FlightState::Flying));
    EXPECT_EQ(again.state.mode, PilotMode::Touchdown);
    EXPECT_TRUE(again.actions.hand_over_landing);
    EXPECT_EQ(again.actions.note, PilotNote::LandAgain);
}

TEST(PilotModeTouchdown, WithoutTelemetryItCountsAsDownAfterAWhile) {
    EXPECT_EQ(step(touchdown(), facts(10.0 + kBlindTouchdown_s)).state.mode, PilotMode::Touchdown);
    const PilotStep out = step(touchdown(), facts(10.0 + kBlindTouchdown_s + 0.01));
    EXPECT_EQ(out.state.mode, PilotMode::Grounded);
    EXPECT_TRUE(quiet(out.actions));
    EXPECT_EQ(out.state.land_requests, 0);
}

TEST(PilotModeTouchdown, TheDeadlineComesBeforeTheBlindRule) {
    PilotTimings quick = kTimings;
    quick.touchdown_timeout_s = 1.0;
    const PilotModeState s = enterTouchdown(PilotModeState{}, 10.0, quick);
    const PilotStep out = stepPilotMode(s, facts(14.0), quick);
    EXPECT_EQ(out.state.mode, PilotMode::Touchdown);
    EXPECT_EQ(out.actions.note, PilotNote::LandAgain);
}

// --- link lost ----------------------------------------------------------------------------------

PilotFacts linkBack(double now_s, std::optional<FlightState> fsm, double outage_s) {
    PilotFacts f = facts(now_s, fsm);
    f.outage_s = outage_s;
    return f;
}

TEST(PilotModeLinkLost, WaitsForTheLinkAndThenForTelemetry) {
    for (const auto& fsm : kFlightStates) {
        PilotFacts f = linkBack(20.0, fsm, 0.5);
        f.link_up = false;
        const PilotStep out = step(state(PilotMode::LinkLost), f);
        EXPECT_EQ(out.state.mode, PilotMode::LinkLost);
        EXPECT_TRUE(quiet(out.actions));
    }
    const PilotStep out = step(state(PilotMode::LinkLost), linkBack(20.0, std::nullopt, 0.5));
    EXPECT_EQ(out.state.mode, PilotMode::LinkLost);
    EXPECT_TRUE(quiet(out.actions));
}

TEST(PilotModeLinkLost, DownMeansItsWatchdogLandedIt) {
    for (const auto& fsm : kFlightStates) {
        if (!onTheGround(fsm)) {
            continue;
        }
        for (double outage_s : {0.5, 5.0}) {
            const PilotStep out = step(state(PilotMode::LinkLost), linkBack(20.0, fsm, outage_s));
            EXPECT_EQ(out.state.mode, PilotMode::Grounded);
            EXPECT_DOUBLE_EQ(out.state.since_s, 10.0);
            EXPECT_EQ(out.actions.note, PilotNote::WatchdogLanded);
            EXPECT_FALSE(out.actions.hand_over_landing);
        }
    }
}

TEST(PilotModeLinkLost, ItsOwnLandingIsWaitedForWithoutARequest) {
    PilotModeState s = state(PilotMode::LinkLost);
    s.land_requests = 2;
    const PilotStep out = step(s, linkBack(20.0, FlightState::Landing, 5.0));
    EXPECT_EQ(out.state.mode, PilotMode::Touchdown);
    EXPECT_DOUBLE_EQ(out.state.since_s, 20.0);
    EXPECT_DOUBLE_EQ(out.state.deadline_s, 26.0);
    EXPECT_EQ(out.state.land_requests, 0);
    EXPECT_TRUE(quiet(out.actions));
}

TEST(PilotModeLinkLost, ATakeoffNobodyAskedForIsLanded) {
    for (double outage_s : {0.5, 5.0}) {
        const PilotStep out =
            step(state(PilotMode::LinkLost), linkBack(20.0, FlightState::TakingOff, outage_s));
        EXPECT_EQ(out.state.mode, PilotMode::Touchdown);
        EXPECT_EQ(out.state.land_requests, 1);
        EXPECT_TRUE(out.actions.hand_over_landing);
        EXPECT_EQ(out.actions.note, PilotNote::TakeoffAfterOutage);
    }
}

TEST(PilotModeLinkLost, AirborneAfterALongOutageIsLanded) {
    for (FlightState fsm : {FlightState::Flying, FlightState::CollisionReaction}) {
        const PilotStep out =
            step(state(PilotMode::LinkLost), linkBack(20.0, fsm, kTimings.watchdog_land_s + 0.01));
        EXPECT_EQ(out.state.mode, PilotMode::Touchdown);
        EXPECT_DOUBLE_EQ(out.state.deadline_s, 26.0);
        EXPECT_TRUE(out.actions.hand_over_landing);
        EXPECT_EQ(out.actions.note, PilotNote::AirborneAfterLongOutage);
    }
}

TEST(PilotModeLinkLost, AShortOutageHoversWhereItIsWithoutStreamingYet) {
    for (FlightState fsm : {FlightState::Flying, FlightState::CollisionReaction}) {
        for (double outage_s : {0.2, kTimings.watchdog_land_s}) {  // the limit itself is short
            const PilotStep out = step(state(PilotMode::LinkLost), linkBack(20.0, fsm, outage_s));
            EXPECT_EQ(out.state.mode, PilotMode::Hovering);
            EXPECT_DOUBLE_EQ(out.state.since_s, 20.0);
            EXPECT_EQ(out.actions.hold, HoldAt::WhereItIs);
            EXPECT_EQ(out.actions.note, PilotNote::LinkBackHovering);
            EXPECT_EQ(out.actions.setpoints, SetpointAction::Keep);
            EXPECT_FALSE(out.actions.hand_over_landing);
        }
    }
}

// --- streaming a plan ---------------------------------------------------------------------------

TEST(PilotModeStreaming, HoveringStreamsItsPlanForever) {
    for (bool finished : {false, true}) {
        PilotFacts f = facts(100.0, FlightState::Flying);
        f.plan_finished = finished;
        const PilotStep out = step(state(PilotMode::Hovering), f);
        EXPECT_EQ(out.state.mode, PilotMode::Hovering);
        EXPECT_DOUBLE_EQ(out.state.since_s, 10.0);
        EXPECT_EQ(out.actions.setpoints, SetpointAction::StreamPlan);
        EXPECT_FALSE(out.actions.note);
    }
}

TEST(PilotModeStreaming, MovingHoversWhenItsPlanEnds) {
    PilotFacts f = facts(20.0, FlightState::Flying);
    EXPECT_EQ(step(state(PilotMode::Moving), f).state.mode, PilotMode::Moving);
    f.plan_finished = true;
    const PilotStep out = step(state(PilotMode::Moving), f);
    EXPECT_EQ(out.state.mode, PilotMode::Hovering);
    EXPECT_DOUBLE_EQ(out.state.since_s, 20.0);
    EXPECT_EQ(out.actions.setpoints, SetpointAction::StreamPlan);
    EXPECT_FALSE(out.actions.hold);  // the end of the plan is the hold point
}

TEST(PilotModeStreaming, LandingHandsOverWhenItsDescentEnds) {
    PilotFacts f = facts(20.0, FlightState::Flying);
    const PilotStep descending = step(state(PilotMode::Landing), f);
    EXPECT_EQ(descending.state.mode, PilotMode::Landing);
    EXPECT_EQ(descending.actions.setpoints, SetpointAction::StreamPlan);
    f.plan_finished = true;
    const PilotStep out = step(state(PilotMode::Landing), f);
    EXPECT_EQ(out.state.mode, PilotMode::Touchdown);
    EXPECT_DOUBLE_EQ(out.state.deadline_s, 26.0);
    EXPECT_EQ(out.state.land_requests, 1);
    EXPECT_TRUE(out.actions.hand_over_landing);
    EXPECT_EQ(out.actions.setpoints, SetpointAction::Keep);
    EXPECT_FALSE(out.actions.note);
}

TEST(PilotModeStreaming, NothingIsStreamedOverALostLink) {
    for (PilotMode m : {PilotMode::Hovering, PilotMode::Moving, PilotMode::Landing}) {
        PilotFacts f = facts(20.0, FlightState::Flying);
        f.link_lost = true;
        const PilotStep out = step(state(m), f);
        EXPECT_EQ(out.state.mode, m);
        EXPECT_EQ(out.actions.setpoints, SetpointAction::Keep);
    }
}

// --- every mode, every fact ---------------------------------------------------------------------

// Properties that hold for every combination: a hand-over always enters Touchdown and counts a
// request, a hold always hovers, plans are streamed only in a streaming mode over a live link,
// and the manual pilot only flies Manual.
TEST(PilotModeAll, EveryTransitionKeepsTheInvariants) {
    int combinations = 0;
    for (PilotMode m : kModes) {
        for (const auto& fsm : kFlightStates) {
            for (int bits = 0; bits < 16; ++bits) {
                for (double now_s : {10.5, 12.0, 12.6, 16.5, 30.0}) {
                    for (double outage_s : {0.5, 5.0}) {
                        PilotModeState s = m == PilotMode::TakingOff   ? takingOff()
                                           : m == PilotMode::Touchdown ? touchdown()
                                                                       : state(m);
                        PilotFacts f = facts(now_s, fsm);
                        f.planner_hovering = (bits & 1) != 0;
                        f.link_up = (bits & 2) != 0;
                        f.link_lost = (bits & 4) != 0;
                        f.plan_finished = (bits & 8) != 0;
                        f.outage_s = outage_s;
                        const PilotStep out = step(s, f);
                        const PilotActions& a = out.actions;
                        ++combinations;
                        if (a.hand_over_landing) {
                            EXPECT_EQ(out.state.mode, PilotMode::Touchdown);
                            EXPECT_EQ(out.state.land_requests, s.land_requests + 1);
                            EXPECT_DOUBLE_EQ(out.state.deadline_s, now_s + 6.0);
                        }
                        if (a.hold) {
                            EXPECT_EQ(out.state.mode, PilotMode::Hovering);
                        }
                        if (a.setpoints == SetpointAction::StreamPlan) {
                            EXPECT_TRUE(flying(out.state.mode));
                            EXPECT_FALSE(f.link_lost);
                        }
                        EXPECT_EQ(a.setpoints == SetpointAction::StreamManual,
                                  m == PilotMode::Manual);
                        EXPECT_EQ(a.setpoints == SetpointAction::StopStreaming,
                                  m == PilotMode::Grounded || m == PilotMode::Stopped);
                        // Modes are left only forward: nothing but the commands starts a flight.
                        if (out.state.mode != m) {
                            EXPECT_NE(out.state.mode, PilotMode::TakingOff);
                            EXPECT_NE(out.state.mode, PilotMode::Moving);
                            EXPECT_NE(out.state.mode, PilotMode::Manual);
                            EXPECT_NE(out.state.mode, PilotMode::Landing);
                            EXPECT_NE(out.state.mode, PilotMode::Stopped);
                            EXPECT_NE(out.state.mode, PilotMode::LinkLost);
                        }
                    }
                }
            }
        }
    }
    EXPECT_EQ(combinations, 9 * 8 * 16 * 5 * 2);
}

TEST(PilotModeAll, EveryModeHasItsOwnName) {
    std::set<std::string> names;
    for (PilotMode m : kModes) {
        names.insert(toString(m));
    }
    EXPECT_EQ(names.size(), kModes.size());
    EXPECT_EQ(names.count("?"), 0u);
}

TEST(PilotModeAll, TheStationStreamsInTheFlyingModesOnly) {
    const std::set<PilotMode> streaming = {PilotMode::Hovering, PilotMode::Moving,
                                           PilotMode::Landing, PilotMode::Manual};
    for (PilotMode m : kModes) {
        EXPECT_EQ(flying(m), streaming.count(m) == 1) << toString(m);
    }
}

}  // namespace
}  // namespace ns::station
