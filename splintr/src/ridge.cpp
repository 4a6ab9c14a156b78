// The Ridge interface has no out-of-line code; this unit anchors its vtables' home.
#include "splintr/ridge.h"
