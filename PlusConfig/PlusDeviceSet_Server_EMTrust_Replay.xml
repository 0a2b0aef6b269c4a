<PlusConfiguration version="2.1">
  <!-- Replays an EMTrust recording (emtrust simulate, or a PLUS capture of the hardware set)
       like PlusServer's SavedDataSource, with "emtrust devices" given this file as its config.
       SequenceFile is looked up next to this file; the replay option names another. -->
  <DataCollection StartupDelaySec="1.0">
    <DeviceSet Name="EMTrust: replay of a recording"
               Description="Recorded EM, optical and video streams served with their recorded timing." />
    <Device Id="TrackedVideoDevice" Type="SavedDataSource" SequenceFile="EMTrustRecording.igs.mha"
            UseData="IMAGE_AND_TRANSFORM" UseOriginalTimestamps="TRUE" RepeatEnabled="TRUE">
      <DataSources>
        <DataSource Type="Video" Id="Video" />
      </DataSources>
      <OutputChannels>
        <OutputChannel Id="EMTrustStream" VideoDataSourceId="Video" />
      </OutputChannels>
    </Device>
  </DataCollection>

  <PlusOpenIGTLinkServer ListeningPort="18944" SendValidTransformsOnly="true"
                         OutputChannelId="EMTrustStream">
    <DefaultClientInfo>
      <MessageTypes>
        <Message Type="TRANSFORM" />
        <Message Type="IMAGE" />
      </MessageTypes>
      <TransformNames>
        <Transform Name="ShaftBodyToTracker" />
        <Transform Name="EmBodyToTracker" />
        <Transform Name="LapBodyToTracker" />
        <Transform Name="TelescopeToTracker" />
        <Transform Name="TipBodyToTracker" />
        <Transform Name="ShaftToEmTracker" />
        <Transform Name="TipToEmTracker" />
      </TransformNames>
      <ImageNames>
        <Image Name="Image" EmbeddedTransformToFrame="Image" />
        <Image Name="Video" EmbeddedTransformToFrame="Video" />
      </ImageNames>
    </DefaultClientInfo>
  </PlusOpenIGTLinkServer>

</PlusConfiguration>
