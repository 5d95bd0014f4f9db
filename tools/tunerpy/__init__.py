"""Python helpers of the tuner project: statistics over runs, reading reports, plotting.

Used by tools/reproduce and tools/plot; Debian's python3 with python3-scipy and
python3-matplotlib (tools/setup.sh installs them).
"""
