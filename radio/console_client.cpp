#include "radio/console_client.hpp"

#include "core/crtp/console.hpp"

namespace ns::radio {

ConsoleClient::ConsoleClient(std::size_t history, std::size_t max_line)
    : history_(history), max_line_(max_line == 0 ? 1 : max_line) {}

void ConsoleClient::setLineHandler(LineHandler handler) {
    std::lock_guard lock(mutex_);
    on_line_ = std::move(handler);
}

std::vector<std::string> ConsoleClient::lines() const {
    std::lock_guard lock(mutex_);
    return {lines_.begin(), lines_.end()};
}

std::string ConsoleClient::partial() const {
    std::lock_guard lock(mutex_);
    return partial_;
}

uint64_t ConsoleClient::bytesReceived() const {
    std::lock_guard lock(mutex_);
    return bytes_;
}

void ConsoleClient::emitLocked(std::vector<std::string>& out) {
    if (!partial_.empty() && partial_.back() == '\r') {
        partial_.pop_back();
    }
    lines_.push_back(partial_);
    while (lines_.size() > history_) {
        lines_.pop_front();
    }
    out.push_back(std::move(partial_));
    partial_.clear();
}

void ConsoleClient::flush() {
    std::vector<std::string> out;
    LineHandler handler;
    {
        std::lock_guard lock(mutex_);
        if (partial_.empty()) {
            return;
        }
        emitLocked(out);
        handler = on_line_;
    }
    if (handler) {
        for (const auto& l : out) {
            handler(l);
        }
    }
}

bool ConsoleClient::handlePacket(const ns::crtp::Packet& packet) {
    if (!packet.is(ns::crtp::Port::Console, 0)) {
        return false;
    }
    const auto text = ns::crtp::decodeConsole(packet);
    if (!text) {
        return true;
    }
    std::vector<std::string> out;
    LineHandler handler;
    {
        std::lock_guard lock(mutex_);
        bytes_ += text->length;
        for (char c : text->view()) {
            if (c == '\n') {
                emitLocked(out);
                continue;
            }
            if (partial_.size() >= max_line_) {
                emitLocked(out);
            }
            partial_ += c;
        }
        handler = on_line_;
    }
    if (handler) {
        for (const auto& l : out) {
            handler(l);
        }
    }
    return true;
}

}  // namespace ns::radio
