<?xml version="1.0" encoding="UTF-8" ?>
<!-- Test fixture: SHM plus UDPv4 on 127.0.0.1 (docs/dds.md 1.2): loopback-only, accepted. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor><transport_id>vfleet_test_shm</transport_id><type>SHM</type></transport_descriptor>
      <transport_descriptor>
        <transport_id>vfleet_test_udp_with_shm</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <maxInitialPeersRange>64</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="vfleet_test_shm_udp">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>vfleet_test_shm</transport_id>
          <transport_id>vfleet_test_udp_with_shm</transport_id>
        </userTransports>
        <builtin>
          <metatrafficUnicastLocatorList><locator><udpv4><address>127.0.0.1</address></udpv4></locator></metatrafficUnicastLocatorList>
          <initialPeersList><locator><udpv4><address>127.0.0.1</address></udpv4></locator></initialPeersList>
        </builtin>
        <defaultUnicastLocatorList><locator><udpv4><address>127.0.0.1</address></udpv4></locator></defaultUnicastLocatorList>
      </rtps>
    </participant>
  </profiles>
</dds>
