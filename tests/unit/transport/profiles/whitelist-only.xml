<?xml version="1.0" encoding="UTF-8" ?>
<!-- Test fixture: loopback whitelist but no locator lists: Fast DDS then still multicasts discovery (docs/dds.md §1.1). The bus must refuse it. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>vfleet_test_udp_wl_only</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <maxInitialPeersRange>64</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="vfleet_test_whitelist_only">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>vfleet_test_udp_wl_only</transport_id></userTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
