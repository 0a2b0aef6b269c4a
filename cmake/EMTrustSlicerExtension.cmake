# EMTrust as a 3D Slicer extension: with -DSlicer_DIR=<a Slicer build tree> the project also
# builds the loadable module (Logic/Slicer, Module/Slicer) with Slicer's macros and against
# Slicer's own VTK, ITK and Qt. Without it, one line says the module is left out and the rest
# builds as always. Never exercised on our machines (no Slicer build tree here).
if(NOT Slicer_DIR)
  message(STATUS "3D Slicer module left out: no Slicer_DIR (give -DSlicer_DIR=<Slicer build tree>)")
  return()
endif()
set(EXTENSION_NAME EMTrust)
# The addresses Slicer's extension index shows: the published repository's (raw file) URL.
set(EMTRUST_REPOSITORY_URL "" CACHE STRING "Where EMTrust is published, for the extension index")
set(EMTRUST_RAW_URL "" CACHE STRING "Base URL of the repository's raw files, for the icon")
set(EXTENSION_HOMEPAGE "${EMTRUST_REPOSITORY_URL}")
set(EXTENSION_CATEGORY "IGT")
set(EXTENSION_CONTRIBUTORS "EMTrust contributors")
string(CONCAT EXTENSION_DESCRIPTION
       "Online detection and correction of electromagnetic tracking errors of a laparoscopic "
       "ultrasound transducer (Feuerstein, Reichl et al., Computer Aided Surgery 2008), fed by "
       "OpenIGTLinkIF from a PlusServer.")
set(EXTENSION_ICONURL "${EMTRUST_RAW_URL}/Resources/Icons/EMTrust.png")
set(EXTENSION_SCREENSHOTURLS "${EMTRUST_RAW_URL}/Resources/Screenshots/EMTrustHost.png")
set(EXTENSION_DEPENDS "NA")
find_package(Slicer REQUIRED)
include(${Slicer_USE_FILE})
