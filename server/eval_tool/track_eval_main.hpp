#pragma once
// percept-eval tracks' command line (argv[0] is "tracks").

namespace percept::eval {

int tracks_main(int argc, char** argv);

}  // namespace percept::eval
