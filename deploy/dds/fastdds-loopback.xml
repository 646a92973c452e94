<?xml version="1.0" encoding="UTF-8" ?>
<!--
  vfleet's default Fast DDS profile: every byte stays on 127.0.0.1.

  - UDPv4 only, on the loopback interface only (no SHM: it cannot reach Cyclone DDS and measured
    no faster for our small samples; docs/dds.md §1.2 and §4).
  - Unicast discovery only: setting metatrafficUnicastLocatorList and defaultUnicastLocatorList
    removes Fast DDS's multicast locators (239.255.0.1), which a whitelist alone does not (§1.1).
  - Initial peers 127.0.0.1 without a port: Fast DDS sends discovery to the ports of participant
    ids 0..maxInitialPeersRange-1. The default range (4) silently stops the 5th participant on a
    host from being found; a fleet of 30+ boats plus services runs on one host, hence 120. No
    more: domains are 250 ports apart, and ids from 120 on reach the next domain's discovery
    ports (with 128, fleets on domains 60 and 61 found each other). The check refuses > 120.

  The bus loads this file explicitly and checks the resulting QoS in code (transport_check.cpp),
  refusing to start if any of the above does not hold. Names (profile_name, transport_id) are
  unique across vfleet's profiles because Fast DDS keeps one table for every file a process loads.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>vfleet_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>120</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="vfleet_loopback" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>vfleet_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>
  </profiles>
</dds>
