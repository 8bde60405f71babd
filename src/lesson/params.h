/* params.h - moved: struct kick_params is sim/params.h now (the simulator's
 * input, below the parser), kick_params_default is declared in
 * lesson/lesson.h. This forward stays only while branches written against
 * the old place land; include sim/params.h. */
#include "sim/params.h"
