#pragma once
// The same evaluations, instantiated in two translation units.
double area_in_first(int scheme_index);
double area_in_second(int scheme_index);
