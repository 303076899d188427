# Plain types every library shares (header-only, no dependencies): the typed config violation.
add_library(dgap_common INTERFACE)
add_library(dgap::common ALIAS dgap_common)
