# EMTrust as a 3D Slicer extension: with -DSlicer_DIR=<a Slicer build tree> the project also
# builds the loadable module (Logic/Slicer, Module/Slicer) with Slicer's macros and against
# Slicer's own VTK, ITK, Qt and MRML, and packages it (`package` target). Without it, one line
# says the module is left out and the rest builds as always. The module reads the message time
# stamps OpenIGTLinkIF keeps, so it is built against the SlicerOpenIGTLink extension
# (SlicerOpenIGTLink_DIR, the extension's build tree) and takes its OpenIGTLink 3 for all of
# EMTrust: one OpenIGTLink library in Slicer's process.
if(NOT Slicer_DIR)
  message(STATUS "3D Slicer module left out: no Slicer_DIR (give -DSlicer_DIR=<Slicer build tree>)")
  return()
endif()
set(EXTENSION_NAME EMTrust)
# The Extensions Index's fields: the addresses are placeholders until EMTrust is published.
set(EMTRUST_REPOSITORY_URL "https://github.com/emtrust/EMTrust"
    CACHE STRING "Where EMTrust is published, for the extension index (placeholder)")
set(EMTRUST_RAW_URL "https://raw.githubusercontent.com/emtrust/EMTrust/main"
    CACHE STRING "Base URL of the repository's raw files, for the icon (placeholder)")
set(EXTENSION_HOMEPAGE "${EMTRUST_REPOSITORY_URL}")
set(EXTENSION_CATEGORY "IGT")
set(EXTENSION_CONTRIBUTORS "EMTrust contributors")
string(CONCAT EXTENSION_DESCRIPTION
       "Online detection and correction of electromagnetic tracking errors of a laparoscopic "
       "ultrasound transducer (Feuerstein, Reichl et al., Computer Aided Surgery 2008), fed by "
       "OpenIGTLinkIF from a PlusServer.")
set(EXTENSION_ICONURL "${EMTRUST_RAW_URL}/Resources/Icons/EMTrust.png")
set(EXTENSION_SCREENSHOTURLS "${EMTRUST_RAW_URL}/Resources/Screenshots/SlicerDemo.png")
set(EXTENSION_DEPENDS "SlicerOpenIGTLink")
set(EXTENSION_STATUS "Beta")
find_package(Slicer REQUIRED)
# An extension is compiled with the flags its Slicer was given: a Slicer built on Debian's ITK
# (../shared/slicer/APPLICATION.md) gets a stand-in for a header of Slicer's ITK fork
# (itkNamespace.h, which Slicer's headers include) that way. Slicer's use file adds them.
if(NOT DEFINED ADDITIONAL_CXX_FLAGS)
  load_cache("${Slicer_DIR}" READ_WITH_PREFIX EMTRUST_SLICER_ ADDITIONAL_CXX_FLAGS)
  set(ADDITIONAL_CXX_FLAGS "${EMTRUST_SLICER_ADDITIONAL_CXX_FLAGS}")
endif()
include(${Slicer_USE_FILE})
find_package(SlicerOpenIGTLink REQUIRED)

# Logic/MRML is built on the MRML core inside Slicer's build (no second one).
set(EMTRUST_SLICER_MRML_INCLUDE_DIRS ${MRMLCore_INCLUDE_DIRS} ${ITKFactoryRegistration_INCLUDE_DIRS})

# Debian's VTK turns VTK_WRAP_PYTHON on at every find_package(VTK), EMTrust's own included; a
# Slicer without Python has no wrapping tools for Slicer's module macros to use.
macro(emtrust_slicer_python_wrapping)
  if(NOT Slicer_USE_PYTHONQT)
    set(VTK_WRAP_PYTHON OFF)
  endif()
endmacro()
