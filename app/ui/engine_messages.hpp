#pragma once
// The station engine's messages (app/station/station_messages.hpp) in the operator's language:
// the engine gives an id and its arguments, this is where the words are. Every id has a text here
// (tests/app/engine_messages_test.cpp compares this table with the engine's English), translated
// in the context "EngineMessage" of translations/nanoswarm_*.ts.
#include "app/station/station_engine.hpp"

#include <QString>

namespace ns::ui {

// The message, translated; arguments (names, numbers) as they are.
QString engineText(const ns::station::StationMessage& m);
// A command's outcome: its message (empty for a plain success).
QString engineText(const ns::station::CommandResult& r);
// An event's text.
QString engineText(const ns::station::StationEvent& e);
// The untranslated source text of an id (the English the engine has too); nullptr: none, which a
// test refuses for every id but Verbatim.
const char* engineMessageSource(ns::station::MessageId id);

}  // namespace ns::ui
