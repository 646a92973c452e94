<?xml version="1.0" encoding="UTF-8" ?>
<!--
  OPT-IN LAN profile: lets vfleet processes on several hosts talk. Never used by default. A bus
  accepts it only when asked explicitly (BusOptions::allow_lan, i.e. a service's LAN option);
  otherwise it refuses to start, listing what is not loopback-only.

  Before using it, edit the three marked places for your network:
    1. interfaceWhiteList: this host's LAN address (keep 127.0.0.1 so that local processes still
       meet over loopback).
    2. initialPeersList: one locator per host of the fleet (its LAN address, no port: Fast DDS
       tries the ports of participant ids 0..maxInitialPeersRange-1 on each).
    3. metatrafficUnicastLocatorList / defaultUnicastLocatorList: this host's LAN address.
  Discovery stays unicast (no multicast locators), so it also works on networks that drop
  multicast, and only the listed hosts are contacted.

  Then start every process with  VFLEET_DDS_PROFILE=/abs/path/deploy/dds/fastdds-lan.xml  and its
  LAN option. For big fleets add a discovery server: vfleet-launch's discovery-server option,
  given ADDR:11811 (ADDR: the launcher host's LAN address), runs one and makes every process it
  starts a client; a process started elsewhere takes the same option (or the environment
  variable VFLEET_DISCOVERY_SERVER). Its initialPeersList then goes unused (docs/dds.md §8).
  (This comment spells no option with its two dashes: XML comments may not contain them.)

  Fixed peers, for big fleets without a server: discovery is announced to the ports of
  participant ids 0..maxInitialPeersRange-1 on every initial peer, 120 as shipped. Set it to the
  most processes one host of the fleet runs, plus one to spare: 50 participants on two hosts sent
  57 % of the discovery packets and were matched 30 % sooner (docs/dds.md §8). Keep the domain at
  101 or below then: above, its ports fall into Linux's ephemeral range (32768 on). Run a capture (tcpdump -ni <iface> udp) once to see that only the listed hosts are
  contacted.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>vfleet_udp_lan</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
          <address>192.168.1.10</address>   <!-- 1. this host's LAN address -->
        </interfaceWhiteList>
        <maxInitialPeersRange>120</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="vfleet_lan">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>vfleet_udp_lan</transport_id>
        </userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>   <!-- 3. this host's LAN address -->
            <locator><udpv4><address>192.168.1.10</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>                <!-- 2. every host of the fleet -->
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
            <locator><udpv4><address>192.168.1.10</address></udpv4></locator>
            <locator><udpv4><address>192.168.1.11</address></udpv4></locator>
          </initialPeersList>
        </builtin>
        <defaultUnicastLocatorList>         <!-- 3. this host's LAN address -->
          <locator><udpv4><address>192.168.1.10</address></udpv4></locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>
  </profiles>
</dds>
