/* The FDIR's error-event counter (thesis 6.4.1): each check that finds the error counts up, each
 * good check counts down, both saturating at the persistence. The fault is raised when the count
 * reaches the persistence (that many errors in a row from a clean state) and cleared when it
 * falls back to zero (that many good checks from a confirmed fault); an intermittent error makes
 * the counter oscillate without toggling the flag. */
#ifndef LEME_FLIGHT_FDIR_COUNTER_H
#define LEME_FLIGHT_FDIR_COUNTER_H

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    int count; /* 0 .. persistence */
    int fault;
} fdir_counter;

void fdir_counter_reset(fdir_counter* counter);
void fdir_counter_check(fdir_counter* counter, int error, int persistence);

#ifdef __cplusplus
}
#endif

#endif
