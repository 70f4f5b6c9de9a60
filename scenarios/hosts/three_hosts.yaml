# Three hosts for `tecs launch SCENARIO --hosts scenarios/hosts/three_hosts.yaml` (docs/dds.md,
# Network): the plant, the reel controller and the crawler planner each on a host of its own.
# On this machine the hosts are network namespaces made for the run (root only), each with one
# interface, tecs0, at its address in a private subnet that exists only inside them, joined by a
# bridge in a namespace of its own; each node gets a Cyclone configuration naming tecs0 and the
# three addresses (unicast discovery, multicast off), written to OUT/dds/HOST.xml. The
# recorder (--recorder process) runs with the plant; a standby or swapped-in controller with the
# reel controller. For a real lab, `tecs config --host ADDRESS --peers ...` writes one host's.
prefix_length: 24
hosts:
  - name: station
    address: 10.77.0.1
    nodes: [plant]
  - name: reels
    address: 10.77.0.2
    nodes: [reel-controller]
  - name: crawler
    address: 10.77.0.3
    nodes: [crawler]
