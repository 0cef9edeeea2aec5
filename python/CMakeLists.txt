# The Python module `torsion`: a package folder with the compiled part (_torsion) next to
# __init__.py, its type stub and py.typed — in the build tree at build/python/torsion (tests
# put build/python on PYTHONPATH), installed into the prefix's site-packages.
pybind11_add_module(_torsion MODULE module.cpp studies.cpp analysis_keywords.cpp)
target_link_libraries(_torsion PRIVATE torsion::torsion torsion::plugins torsion_fit_record)
set(TORSION_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/torsion)
set_target_properties(_torsion PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TORSION_PYTHON_PACKAGE})
foreach(file __init__.py _torsion.pyi py.typed)
  configure_file(torsion/${file} ${TORSION_PYTHON_PACKAGE}/${file} COPYONLY)
endforeach()

set(TORSION_PYTHON_SITE
    ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
install(TARGETS _torsion LIBRARY DESTINATION ${TORSION_PYTHON_SITE}/torsion)
install(FILES torsion/__init__.py torsion/_torsion.pyi torsion/py.typed
        DESTINATION ${TORSION_PYTHON_SITE}/torsion)
