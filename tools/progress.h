#pragma once
// The text of `illum render`'s progress bar (apps/illum/render_command.cpp draws it).

#include <string>

namespace illum {

// "1:05" (minutes:seconds) or "2:03:07" (hours too), `seconds` rounded to the nearest
// whole second; negative or non-finite as "0:00".
std::string clockTime(double seconds);

// "[################                        ]  40%  0:06 elapsed, 0:09 left": `done` of
// `total` tiles after `elapsedSeconds`; what is left is estimated at the rate so far,
// elapsed * (total - done) / done, and shown as "--:--" before the first tile is done.
std::string progressLine(int done, int total, double elapsedSeconds);

}  // namespace illum
