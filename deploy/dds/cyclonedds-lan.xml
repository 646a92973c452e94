<?xml version="1.0" encoding="UTF-8"?>
<!--
  OPT-IN LAN configuration for Cyclone DDS builds: lets vfleet processes on several hosts talk.
  Never used by default. A bus accepts it only when asked explicitly (a service's LAN option);
  otherwise it refuses to start, listing what is not loopback-only.

  Before using it, edit the two marked places for your network:
    1. NetworkInterface: this host's LAN interface (its name, or address="...").
    2. Peers: one Peer per host of the fleet (its LAN address, no port: Cyclone tries the ports of
       participant indices 0..MaxAutoParticipantIndex on each).
  Discovery stays unicast (AllowMulticast false), so it also works on networks that drop
  multicast, and only the listed hosts are contacted. Processes on one host still meet through
  their own peer entry.

  Fixed peers, for big fleets: every participant announces itself to each peer on the ports of
  all participant indices 0..MaxAutoParticipantIndex, 120 of them as shipped. Set it to the most
  processes one host of the fleet runs (one to spare for a restart) and those announcements go
  only where a process can be: 10 participants on two hosts sent a quarter of the discovery
  packets, 50 about as many (docs/dds.md §8). Keep the domain at 101 or below then: above, its ports fall into
  Linux's ephemeral range (32768 on), where any socket may take an index's port.

  Then start every process with  VFLEET_CYCLONEDDS_CONFIG=/abs/path/deploy/dds/cyclonedds-lan.xml
  and its LAN option. A host running Fast DDS processes too needs deploy/dds/fastdds-lan.xml for
  them, listing the same hosts.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="eth0"/>   <!-- 1. this host's LAN interface -->
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>119</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="192.168.1.10"/>   <!-- 2. every host of the fleet, this one included -->
        <Peer address="192.168.1.11"/>
      </Peers>
    </Discovery>
    <Internal>
      <!-- A process ends within a second of SIGTERM: its writers' unacknowledged data (to a
           reader whose process died) holds their deletion back this long at most, not 1 s. -->
      <WriterLingerDuration>100 ms</WriterLingerDuration>
    </Internal>
  </Domain>
</CycloneDDS>
