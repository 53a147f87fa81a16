#pragma once

namespace octotrav::scenarios {

/// `octotrav scenario ...`: argv[0] is "scenario".
///   scenario run FILE.yaml [--report DIR] [--robot CONFIG] [--max-scans N] [--quiet]
///   scenario run --all [--report DIR] [--robot CONFIG] [--smoke] [--quiet]
///   scenario generate --seed N --out DIR
///   scenario list
/// Prints the table of scores on stdout; returns 0 when every scenario met its expectations,
/// 1 when one missed, 2 on bad usage or bad input (with a message on stderr).
int scenarioCommandMain(int argc, char** argv);

}  // namespace octotrav::scenarios
