<?xml version="1.0" encoding="UTF-8"?>
<!--
  vfleet's default Cyclone DDS configuration: UDP on the loopback interface only, no multicast,
  unicast discovery of the participants on this host (docs/dds.md §1.3).

  Every vfleet process built with -DVFLEET_DDS=cyclonedds reads this file itself, checks it in code
  (common/transport/cyclonedds/config.hpp) and hands exactly this text to dds_create_domain;
  $CYCLONEDDS_URI is not used. Another file: the services' dds-profile option, or
  $VFLEET_CYCLONEDDS_CONFIG.

  - ParticipantIndex auto: Cyclone 0.10's default (none) finds no peer when multicast is off.
  - MaxAutoParticipantIndex 119: participant indices 0..119 (ports 7410 + 2i on domain 0), as far as
    the Fast DDS loopback profile's maxInitialPeersRange reaches, so that a fleet mixing both
    builds on one host finds every participant; the default (9) stops the 11th process. No
    further: domains are 250 ports apart, and a larger index would reach the next domain's
    discovery ports (fleets on neighbouring domains met that way). The check refuses > 119.
  - Cyclone binds its receive sockets to 0.0.0.0 but sends only from 127.0.0.1.
  - WriterLingerDuration 100 ms: Cyclone's default, 1 s per writer deleted with data a dead
    reader never acknowledged, would hold a service's exit on SIGTERM for seconds.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>119</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <!-- A process ends within a second of SIGTERM: its writers' unacknowledged data (to a
           reader whose process died) holds their deletion back this long at most, not 1 s. -->
      <WriterLingerDuration>100 ms</WriterLingerDuration>
    </Internal>
  </Domain>
</CycloneDDS>
