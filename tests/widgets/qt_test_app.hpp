#pragma once
// One QApplication for the whole widget suite, created on first use inside a test (so gtest_main
// can stay the entry point and --gtest_list_tests needs no display). It is never destroyed:
// tearing Qt down from a static destructor after main() returns is not safe.
#include <QApplication>
#include <QImage>
#include <QThread>
#include <QWidget>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>

namespace ns::widgets::test {

inline QApplication& testApp() {
    static QApplication* app = [] {
        if (std::getenv("QT_QPA_PLATFORM") == nullptr) {
            setenv("QT_QPA_PLATFORM", "offscreen", 0);
        }
        static int argc = 1;
        static char name[] = "test_widgets";
        static char* argv[] = {name, nullptr};
        return new QApplication(argc, argv);
    }();
    return *app;
}

// Runs the event loop until `done` holds or `timeout_ms` passed; the last check decides.
inline bool waitFor(const std::function<bool()>& done, int timeout_ms = 10000) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (std::chrono::steady_clock::now() < end) {
        QCoreApplication::processEvents();
        if (done()) {
            return true;
        }
        QThread::msleep(2);
    }
    return done();
}

// Standard deviation of the grey level (0…1) over an image: a blank (uniform) grab gives ~0.
inline double greyStdDev(const QImage& image) {
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    double sum = 0.0;
    double sum2 = 0.0;
    const double n = static_cast<double>(img.width()) * img.height();
    for (int y = 0; y < img.height(); ++y) {
        const QRgb* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x) {
            const double g = qGray(line[x]) / 255.0;
            sum += g;
            sum2 += g * g;
        }
    }
    const double mean = sum / n;
    return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

// Pixels within `tolerance` (per channel) of a colour.
inline int countColor(const QImage& image, const QColor& c, int tolerance = 40) {
    const QImage img = image.convertToFormat(QImage::Format_RGB32);
    int count = 0;
    for (int y = 0; y < img.height(); ++y) {
        const QRgb* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
        for (int x = 0; x < img.width(); ++x) {
            if (std::abs(qRed(line[x]) - c.red()) <= tolerance &&
                std::abs(qGreen(line[x]) - c.green()) <= tolerance &&
                std::abs(qBlue(line[x]) - c.blue()) <= tolerance) {
                ++count;
            }
        }
    }
    return count;
}

}  // namespace ns::widgets::test
