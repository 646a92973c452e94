<?xml version="1.0" encoding="UTF-8" ?>
<!-- Test fixture: loopback-only but with maxInitialPeersRange 128: discovery would reach the next domain's ports (domains are 250 ports apart), where two fleets on neighbouring domains meet. The bus must refuse it. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>vfleet_test_udp_range128</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <maxInitialPeersRange>128</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="vfleet_test_wide_range">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>vfleet_test_udp_range128</transport_id></userTransports>
        <builtin>
          <metatrafficUnicastLocatorList><locator><udpv4><address>127.0.0.1</address></udpv4></locator></metatrafficUnicastLocatorList>
          <initialPeersList><locator><udpv4><address>127.0.0.1</address></udpv4></locator></initialPeersList>
        </builtin>
        <defaultUnicastLocatorList><locator><udpv4><address>127.0.0.1</address></udpv4></locator></defaultUnicastLocatorList>
      </rtps>
    </participant>
  </profiles>
</dds>
