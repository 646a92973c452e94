<?xml version="1.0" encoding="UTF-8" ?>
<!-- Test fixture: Fast DDS's builtin transports (every interface, multicast). The bus must refuse it. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="vfleet_test_builtin">
      <rtps>
        <useBuiltinTransports>true</useBuiltinTransports>
      </rtps>
    </participant>
  </profiles>
</dds>
