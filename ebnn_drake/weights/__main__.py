"""python -m ebnn_drake.weights STUDY_DIR: ship a reproduce study's learners (see ship())."""

import sys

from ebnn_drake.weights import ship

if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: python -m ebnn_drake.weights STUDY_DIR (an ebnn-drake reproduce --out)")
    print(f"wrote {ship(sys.argv[1])}")
