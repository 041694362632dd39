add_library(fmbs_loading STATIC common/Loading.cpp)
target_link_libraries(fmbs_loading PUBLIC fmbs_model)

# aba/ and simbody/ add their libraries here.
