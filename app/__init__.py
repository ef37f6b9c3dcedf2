"""advcoord HTTP service (FastAPI). Routes are thin: validate, call solvers, convert."""
