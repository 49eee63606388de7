#include "units.hpp"

std::vector<unit_result> evaluate_in_first() {
    return {evaluate_whale<submoments::linear>(), evaluate_whale<submoments::chaikin>(),
            evaluate_whale<submoments::cubic_bspline>()};
}
