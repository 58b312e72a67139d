// Test modes (t<n>, Defs.h TESTE_*) and the MATLAB stream operation modes (o6/o7, o8) and the
// dump-again modes (o2, o3). Every mode ends with x (t11: "xxx") and returns to the menu.
#pragma once
#include <stdint.h>

namespace modes {
void run_test(int32_t n);
void run_operation(int32_t n);
uint16_t stack_free_bytes();  // smallest free stack seen since boot (stack painting)
}  // namespace modes
