#pragma once
// percept-eval free-space (free_space_command.cpp).

namespace percept::eval {

int free_space_main(int argc, char** argv);

}  // namespace percept::eval
