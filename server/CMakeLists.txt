# Filled in by the service layer (issue 4).
