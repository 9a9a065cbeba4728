#pragma once
// View → Language: English / Slovenčina / Deutsch, each named in its own language. The choice is
// saved (QSettings, translator.hpp) and applies at the next start: the console's widgets build
// their texts once, so switching a running console would leave it half in one language and half
// in the other. A note says so, in the current and in the chosen language.
class QMenu;

namespace ns::ui {

class MainWindow;

// Adds the submenu (object name "languageMenu") to the window's View menu.
void installLanguageMenu(MainWindow& window);

}  // namespace ns::ui
