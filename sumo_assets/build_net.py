"""Rebuild the shipped nets from their plain XML sources (src/ folders):  python sumo_assets/build_net.py"""

from tsc_kit.sim.scenario import NETS, build_net

if __name__ == "__main__":
    for name in NETS:
        print(f"wrote {build_net(name)}")
