"""Ship learners as a set of weights (see ship() and ship_campaign_set()):

    python -m ebnn_drake.weights STUDY_DIR                   # a reproduce study's, into cpu/
    python -m ebnn_drake.weights CAMPAIGN_DIR SET DEST [SPEC] # one set a campaign trained
"""

import sys

from ebnn_drake.weights import ship, ship_campaign_set

if __name__ == "__main__":
    if len(sys.argv) == 2:
        print(f"wrote {ship(sys.argv[1])}")
    elif len(sys.argv) in (4, 5):
        print(f"wrote {ship_campaign_set(*sys.argv[1:])}")
    else:
        sys.exit(__doc__)
