#pragma once

namespace octotrav::tactile {

/// `octotrav tactile render FRAME_FILE --out DIR [--method nearest|linear|cubic]
/// [--robot CONFIG]` (and --help). argv[0] is "tactile". Writes, for the last frame of each
/// module in FRAME_FILE (tactile.csv format), DIR/pressure.png, DIR/profile.png,
/// DIR/profile.csv and DIR/pressure_<pad>.csv, and lists the files written on stdout.
/// @return 0 on success, 2 on bad usage or bad input (message on stderr).
int tactileCommandMain(int argc, char** argv);

}  // namespace octotrav::tactile
