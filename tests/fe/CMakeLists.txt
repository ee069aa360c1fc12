# FE building blocks: quadrature exactness, Lagrange bases, isoparametric maps, simplex geometry.
fsi_add_gtest(NAME fe_quadrature SOURCES quadrature_test.cpp LIBS fsi_common_fe LABELS unit)
fsi_add_gtest(NAME fe_basis SOURCES basis_test.cpp LIBS fsi_common_fe LABELS unit)
fsi_add_gtest(NAME fe_geometry SOURCES geometry_test.cpp LIBS fsi_common_fe LABELS unit)
