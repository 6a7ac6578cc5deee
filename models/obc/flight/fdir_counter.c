#include "fdir_counter.h"

void fdir_counter_reset(fdir_counter* counter) {
    counter->count = 0;
    counter->fault = 0;
}

void fdir_counter_check(fdir_counter* counter, int error, int persistence) {
    if (persistence < 1) persistence = 1;
    if (counter->count > persistence) counter->count = persistence;
    if (error) {
        if (counter->count < persistence) ++counter->count;
        if (counter->count == persistence) counter->fault = 1;
    } else {
        if (counter->count > 0) --counter->count;
        if (counter->count == 0) counter->fault = 0;
    }
}
