/* Base layer (include/topspin/base.h): an algorithm sizes its arrays with the base limits alone,
 * and the data pool of the application layer (app.h) is sized by the same limits, so a module
 * built against base.h exchanges whole arrays with the pool. */
#include "topspin/base.h"
#include "topspin/app.h"
#include "ts_test.h"

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

static void test_pool_sized_by_base_limits(void)
{
    ts_sensors_t s;
    ts_actuators_t a;
    CU_ASSERT_EQUAL(COUNT(s.gyro.rate_radps), TS_MAX_GYROS);
    CU_ASSERT_EQUAL(COUNT(s.wheels.speed_radps), TS_MAX_WHEELS);
    CU_ASSERT_EQUAL(COUNT(a.coil_dipole_Am2), TS_MAX_COILS);
    CU_ASSERT_EQUAL(COUNT(a.wheel_torque_Nm), TS_MAX_WHEELS);
    /* the counts travel in uint8_t fields of the pool */
    CU_ASSERT(TS_MAX_GYROS <= 255 && TS_MAX_WHEELS <= 255 && TS_MAX_COILS <= 255);
}

int main(void)
{
    const ts_test_case_t cases[] = {
        {"data pool sized by the base limits", test_pool_sized_by_base_limits}};
    return TS_RUN_SUITE("base", cases);
}
