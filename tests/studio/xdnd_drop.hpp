// Drag and drop for the GUI test: one XDND drop of a uri-list on an X window (xdnd_drop.cpp).
#pragma once
#include <string>

namespace inbetween::studio::test {

// Drops `uri_list` ("file:///path\r\n" lines) on X window `target` of `display` at screen position
// (x, y). Empty on success, else what went wrong.
std::string xdnd_drop(const std::string& display, unsigned long target, int x, int y, const std::string& uri_list);

}  // namespace inbetween::studio::test
