//! GLU: utility library built on the safe context API.
